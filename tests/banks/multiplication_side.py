WRONG = {
    "always-pre": (
        "an axis of the moving body taken for a fixed one",
        """
def multiplication_side(sentence):
    return "pre"
""",
    ),
    "always-post": (
        "a fixed axis taken for one of the body",
        """
def multiplication_side(sentence):
    return "post"
""",
    ),
    "swapped": (
        "the two sides swapped throughout",
        """
def multiplication_side(sentence):
    fixed = {"a", "c", "f", "g"}
    return "post" if sentence in fixed else "pre"
""",
    ),
    "vertical-means-fixed": (
        "the word 'vertical'",
        """
def multiplication_side(sentence):
    return {"a": "pre", "b": "post", "c": "pre", "d": "post",
            "e": "pre", "f": "post", "g": "pre", "h": "post"}[sentence]
""",
    ),
    "numbers-read-as-fixed": (
        "an axis of the moving body taken for a fixed one",
        """
def multiplication_side(sentence):
    return {"a": "pre", "b": "post", "c": "pre", "d": "pre",
            "e": "post", "f": "pre", "g": "pre", "h": "post"}[sentence]
""",
    ),
    "spelled-as-product": (
        "exactly as spelled",
        """
def multiplication_side(sentence):
    return "R R_sb" if sentence in "acfg" else "R_sb R"
""",
    ),
}

CORRECT = {
    "by-the-frame-named": """
def multiplication_side(sentence):
    about_the_room = "acfg"
    return "pre" if sentence in about_the_room else "post"
""",
    "if-chain": """
def multiplication_side(sentence):
    if sentence in ("b", "d", "e", "h"):
        return "post"
    return "pre"
""",
}

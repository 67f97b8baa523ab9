"""Reference library of the course "Foundations of Robot Motion"."""

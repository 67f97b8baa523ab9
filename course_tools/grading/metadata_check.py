"""nbgrader's check of the cells' nbgrader metadata, its JSON schema compiled once per process.

nbgrader's ``CheckCellMetadata`` runs twice in every autograde (after sanitizing and at the
end) and calls ``jsonschema.validate`` for each cell, which first checks the schema itself
against JSON Schema's meta-schema: about 85% of the check's time, 0.1-0.3 s of each graded
notebook here. :class:`CheckCellMetadata` runs nbgrader's own validator (its rules, messages and
exceptions) with a validator of nbgrader's schema built once per process instead, and
:func:`refusal` says why it refuses one cell (:class:`course_tools.grading.autograde.RepairCells`
repairs such a cell before the check).
"""

from __future__ import annotations

import functools
import traceback

import jsonschema
from nbgrader import preprocessors
from nbgrader.nbgraderformat import ValidationError
from nbgrader.nbgraderformat.common import (
    BaseMetadataValidator,
    SchemaMismatchError,
    SchemaTooNewError,
    SchemaTooOldError,
)
from nbgrader.nbgraderformat.v3 import MetadataValidatorV3

from ..common import cells as nbcells


class _SchemaCompiledOnce(BaseMetadataValidator):
    """``BaseMetadataValidator.validate_cell``, with the schema's validator reused."""

    def validate_cell(self, cell) -> None:
        meta = nbcells.written_nbgrader_meta(cell)
        if meta is None:
            return
        version = meta.get("schema_version", 0)
        if version < self.schema_version:
            raise SchemaTooOldError(
                f"Outdated schema version: {version} (expected {self.schema_version})",
                version,
                self.schema_version,
            )
        if version > self.schema_version:
            raise SchemaTooNewError(
                f"Schema version is too new: {version} (expected {self.schema_version})",
                version,
                self.schema_version,
            )
        error = jsonschema.exceptions.best_match(self._schema_validator.iter_errors(meta))
        if error is not None:
            raise error

    @functools.cached_property
    def _schema_validator(self) -> jsonschema.protocols.Validator:
        cls = jsonschema.validators.validator_for(self.schema)
        cls.check_schema(self.schema)  # once, where jsonschema.validate does it per cell
        return cls(self.schema)


class MetadataValidator(MetadataValidatorV3, _SchemaCompiledOnce):
    """nbgrader's current validator (schema 3): its rules run first, and its call of the base
    class's ``validate_cell`` reaches :class:`_SchemaCompiledOnce` (the method order)."""


@functools.cache
def shared_validator() -> MetadataValidator:
    """One validator per process (nbgrader makes one per check, reading its three schema files)."""
    return MetadataValidator()


def refusal(cell) -> str | None:
    """Why nbgrader's check refuses the cell's nbgrader metadata (its message), or None when it
    passes or the cell has none."""
    if nbcells.written_nbgrader_meta(cell) is None:
        return None
    try:
        shared_validator().validate_cell(cell)
    except Exception as exc:  # nbgrader's errors, or a KeyError or TypeError of metadata of
        # another shape: nbgrader's check fails on it the same way
        return f"{type(exc).__name__}: {exc}"[:300]
    return None


class CheckCellMetadata(preprocessors.CheckCellMetadata):
    """nbgrader's preprocessor, with :class:`MetadataValidator`; a schema version it does not
    know fails the notebook as any other refusal does (nbgrader's autograde stops the whole
    class's grading at a schema mismatch, and asks to update nbgrader or the notebooks)."""

    def preprocess(self, nb, resources):
        try:
            shared_validator().validate_nb(nb)
        except (ValidationError, SchemaMismatchError):  # as nbgrader reports a refusal
            self.log.error(traceback.format_exc())
            msg = "Notebook failed to validate; the nbgrader metadata may be corrupted."
            self.log.error(msg)
            raise ValidationError(msg) from None
        return nb, resources

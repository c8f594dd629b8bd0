"""Error types shared by every part of PedNav.

``InputError`` means the user's data or parameters are wrong and the message
says what and where; ``InternalError`` means PedNav itself failed.  The
Processing layer turns both into ``QgsProcessingException``.
"""


class PedNavError(Exception):
    """Base class of every error PedNav raises on purpose."""


class InputError(PedNavError, ValueError):
    """Bad input: the message names the file, line, field or feature and what was expected."""

    def __init__(self, message, *, source=None, line=None, field=None, feature=None):
        self.source = source
        self.line = line
        self.field = field
        self.feature = feature
        where = []
        if source is not None:
            where.append(str(source))
        if line is not None:
            where.append(f"line {line}")
        if feature is not None:
            where.append(f"feature {feature}")
        if field is not None:
            where.append(f"field '{field}'")
        self.where = ", ".join(where)
        super().__init__(f"{self.where}: {message}" if where else message)


class InternalError(PedNavError, RuntimeError):
    """A failure inside PedNav that is not the user's fault."""


class CancelledError(PedNavError):
    """The user cancelled the run; nothing was written."""

"""The one error every reader raises for a file that is not what it should be."""


class FormatError(ValueError):
    """A file that is not the rubicon output it should be, or of a format version this package
    does not read. The message starts with the file's name and, where there is one, the place
    (a byte offset for the replay, a line for the timeline, a key for the report)."""

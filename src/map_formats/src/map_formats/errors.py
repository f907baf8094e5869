"""The error every reader of map_formats raises on bad input."""


class MapFormatError(ValueError):
    """A map or world file that cannot be read; the message is one line naming the file and the problem."""

"""Decoding an image file into the 8-bit channels the map formats classify.

As the simulator's C++ loader (stb_image) does: 16-bit images are reduced to their high byte, and a
grey + alpha image keeps its grey channel first. OpenCV loads colour as BGR, which does not matter for
either rule here (map_server averages the colour channels; Stage looks at the first channel of an RGB
image, which is red: see `first_channel`).
"""
import os

import cv2
import numpy as np

from .errors import MapFormatError

# Beyond this the decoded image alone would take gigabytes; real floor plans are far below it.
MAX_PIXELS = 100_000_000


def read_image(path):
    """(rows, cols, channels) uint8 array of an image file; row 0 is the image's top row."""
    # Checked first: OpenCV prints its own warning for a missing file, the user wants one line.
    if not os.path.isfile(path):
        raise MapFormatError("image %s: no such file" % path)
    # From the header, so a 20000 x 20000 bitmap is refused before it is decoded.
    size = _png_size(path)
    if size is not None and size[0] * size[1] > MAX_PIXELS:
        raise MapFormatError("image %s: %d x %d pixels is more than the %d million this tool reads"
                             % (path, size[1], size[0], MAX_PIXELS // 1_000_000))
    img = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    if img is None or img.size == 0:
        raise MapFormatError("image %s: not an image this tool can decode (PNG, PGM, JPEG, BMP, TIFF ...)" % path)
    if img.dtype == np.uint16:
        img = (img >> 8).astype(np.uint8)
    elif img.dtype != np.uint8:
        raise MapFormatError("image %s: %s pixels are not supported (8- or 16-bit integers only)" % (path, img.dtype))
    if img.ndim == 2:
        img = img[:, :, None]
    elif img.shape[2] == 4:
        img = img[:, :, [2, 1, 0, 3]]        # BGRA -> RGBA, the order stb_image gives the C++ loader
    elif img.shape[2] == 3:
        img = img[:, :, ::-1]                 # BGR -> RGB
    return np.ascontiguousarray(img)


def _png_size(path):
    """(rows, cols) from a PNG's header, else None (other formats are decoded to learn their size)."""
    with open(path, "rb") as f:
        header = f.read(24)
    if header.startswith(b"\x89PNG\r\n\x1a\n") and len(header) >= 24:
        cols = int.from_bytes(header[16:20], "big")
        rows = int.from_bytes(header[20:24], "big")
        return rows, cols
    return None


def colour_channels(img):
    """The channels that carry colour: alpha (the last of 2 or 4) excluded."""
    return img[:, :, :img.shape[2] - 1] if img.shape[2] in (2, 4) else img


def average_grey(img, alpha_over=None):
    """Float grey 0-255, the mean of the colour channels (map_server's rule).

    Alpha is ignored, as map_server does, unless `alpha_over` is given: then the grey is composited over
    that background value (a floor plan drawn on a transparent canvas).
    """
    grey = colour_channels(img).astype(np.float64).mean(axis=2)
    if alpha_over is not None and img.shape[2] in (2, 4):
        alpha = img[:, :, -1].astype(np.float64) / 255.0
        grey = alpha * grey + (1.0 - alpha) * float(alpha_over)
    return grey


def first_channel(img):
    """Stage's rule looks at the first channel of each pixel only."""
    return img[:, :, 0]

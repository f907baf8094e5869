"""map_server maps: the classification against hand-computed pixels and every bad input with its message."""
import os

import cv2
import numpy as np
import pytest

from map_formats import MapFormatError
from map_formats import map_server


def write_map(tmp_path, pixels, yaml_text=None, name="map.png"):
    cv2.imwrite(str(tmp_path / name), np.asarray(pixels))
    text = yaml_text if yaml_text is not None else "image: %s\nresolution: 0.1\norigin: [1.0, 2.0, 0.0]\n" % name
    (tmp_path / "map.yaml").write_text(text)
    return str(tmp_path / "map.yaml")


def test_trinary_rule_and_orientation(tmp_path):
    # Top row: black (occupied), mid grey (unknown), white (free); bottom row all white.
    img = np.array([[0, 128, 255], [255, 255, 255], [254, 205, 204]], np.uint8)
    meta, data = map_server.load(write_map(tmp_path, img))
    assert meta.resolution == 0.1 and meta.origin == (1.0, 2.0, 0.0) and meta.mode == "trinary"
    # Row 0 of the result is the image's bottom row (y up).
    assert data[2].tolist() == [100, -1, 0]
    assert data[1].tolist() == [0, 0, 0]
    # p = (255 - v) / 255: 205 -> 0.196 (not < 0.196: unknown), 204 -> 0.2 unknown, 254 free.
    assert data[0].tolist() == [0, -1, -1]


def test_negate_and_thresholds(tmp_path):
    img = np.array([[0, 100, 255]] * 3, np.uint8)
    path = write_map(tmp_path, img, "image: map.png\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 1\n"
                                    "occupied_thresh: 0.9\nfree_thresh: 0.1\n")
    _, data = map_server.load(path)
    # negate: p = v / 255 -> 0 free, 0.39 unknown, 1.0 occupied.
    assert data[0].tolist() == [0, -1, 100]


def test_colour_channels_are_averaged_and_alpha_ignored(tmp_path):
    bgra = np.zeros((3, 3, 4), np.uint8)
    bgra[..., :3] = 255
    bgra[..., 3] = 0            # fully transparent, still free: map_server ignores alpha
    bgra[0, 0, :3] = (0, 0, 255)  # mean 85 -> p 0.67 occupied
    _, data = map_server.load(write_map(tmp_path, bgra))
    assert data[2, 0] == 100 and (data[:2] == 0).all()


def test_sixteen_bit_image_is_read_by_its_high_byte(tmp_path):
    img = np.full((4, 4), 65535, np.uint16)
    img[0, 0] = 0
    _, data = map_server.load(write_map(tmp_path, img))
    assert data[3, 0] == 100 and data.sum() == 100


def test_resolution_override(tmp_path):
    meta, _ = map_server.load(write_map(tmp_path, np.full((3, 3), 255, np.uint8)), resolution=0.25)
    assert meta.resolution == 0.25


@pytest.mark.parametrize("yaml_text, message", [
    ("image: map.png\nresolution: 0.1\n", "missing key 'origin'"),
    ("image: map.png\norigin: [0, 0, 0]\n", "missing key 'resolution'"),
    ("resolution: 0.1\norigin: [0, 0, 0]\n", "missing key 'image'"),
    ("image: map.png\nresolution: -0.1\norigin: [0, 0, 0]\n", "resolution must be > 0, got -0.1"),
    ("image: map.png\nresolution: 0\norigin: [0, 0, 0]\n", "resolution must be > 0, got 0"),
    ("image: map.png\nresolution: fine\norigin: [0, 0, 0]\n", "resolution must be a number, got 'fine'"),
    ("image: map.png\nresolution: 0.1\norigin: [0, 0]\n", "origin must be three numbers [x, y, yaw], got [0, 0]"),
    ("image: map.png\nresolution: 0.1\norigin: [0, a, 0]\n", "origin must be three numbers"),
    ("image: map.png\nresolution: 0.1\norigin: 5\n", "origin must be three numbers"),
    ("image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 2\n", "negate must be 0 or 1, got 2"),
    ("image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 1.5\n",
     "occupied_thresh must be in [0, 1], got 1.5"),
    ("image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\nfree_thresh: -0.2\n", "free_thresh must be in [0, 1], got -0.2"),
    ("image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\nfree_thresh: 0.7\n",
     "free_thresh (0.7) must be below occupied_thresh (0.65)"),
    ("image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\nmode: raw\n", "mode 'raw' is not supported"),
    ("image: [map.png]\nresolution: 0.1\norigin: [0, 0, 0]\n", "image must be a file name"),
    ("- just\n- a list\n", "expected a mapping"),
    ("image: map.png\nresolution: [0.1\n", "not valid YAML"),
])
def test_bad_yaml_is_refused_with_its_reason(tmp_path, yaml_text, message):
    path = write_map(tmp_path, np.full((3, 3), 255, np.uint8), yaml_text)
    with pytest.raises(MapFormatError) as err:
        map_server.load(path)
    assert message in str(err.value)
    assert str(path) in str(err.value) and "\n" not in str(err.value)


def test_missing_yaml_and_missing_image(tmp_path):
    with pytest.raises(MapFormatError, match="no such file"):
        map_server.load(str(tmp_path / "absent.yaml"))
    (tmp_path / "map.yaml").write_text("image: gone.png\nresolution: 0.1\norigin: [0, 0, 0]\n")
    with pytest.raises(MapFormatError, match=r"gone\.png: no such file"):
        map_server.load(str(tmp_path / "map.yaml"))


def test_image_that_is_not_an_image(tmp_path):
    (tmp_path / "map.png").write_bytes(os.urandom(200))
    (tmp_path / "map.yaml").write_text("image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\n")
    with pytest.raises(MapFormatError, match="not an image this tool can decode"):
        map_server.load(str(tmp_path / "map.yaml"))


def test_one_pixel_image_is_too_small(tmp_path):
    with pytest.raises(MapFormatError, match="1 x 1 pixels is too small for a map"):
        map_server.load(write_map(tmp_path, np.full((1, 1), 255, np.uint8)))


def test_huge_png_is_refused_from_its_header(tmp_path):
    # A valid PNG header claiming 20000 x 20000 pixels: refused before decoding anything.
    import struct
    import zlib
    ihdr = struct.pack(">IIBBBBB", 20000, 20000, 8, 0, 0, 0, 0)
    chunk = b"IHDR" + ihdr
    png = b"\x89PNG\r\n\x1a\n" + struct.pack(">I", len(ihdr)) + chunk + struct.pack(">I", zlib.crc32(chunk))
    (tmp_path / "map.png").write_bytes(png)
    (tmp_path / "map.yaml").write_text("image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\n")
    with pytest.raises(MapFormatError, match="20000 x 20000 pixels is more than the 100 million"):
        map_server.load(str(tmp_path / "map.yaml"))

"""Transforms of a grid and its label image used by the evaluation and the benchmark:
rotation (a building at any angle in the map frame) and block resampling (0.05 m bitmaps
to a 0.1 m SLAM-like grid)."""
import math

import cv2
import numpy as np

_CODE = {-1: 0, 0: 1, 100: 2}


def _to_code(data):
    code = np.zeros(data.shape, np.uint8)
    code[data == 0] = 1
    code[data >= 65] = 2
    return code


def _from_code(code):
    out = np.full(code.shape, -1, np.int8)
    out[code == 1] = 0
    out[code == 2] = 100
    return out


def rotate(data, labels, degrees):
    """Rotate grid and labels by `degrees` (counter-clockwise) about the centre, growing the canvas."""
    h, w = data.shape
    a = math.radians(degrees)
    nw = int(math.ceil(abs(w * math.cos(a)) + abs(h * math.sin(a)))) + 2
    nh = int(math.ceil(abs(w * math.sin(a)) + abs(h * math.cos(a)))) + 2
    # Rows grow upwards in the grid, so a counter-clockwise rotation in the map frame is a
    # clockwise one in image coordinates.
    m = cv2.getRotationMatrix2D((w / 2.0, h / 2.0), -degrees, 1.0)
    m[0, 2] += nw / 2.0 - w / 2.0
    m[1, 2] += nh / 2.0 - h / 2.0
    code = cv2.warpAffine(_to_code(data), m, (nw, nh), flags=cv2.INTER_NEAREST, borderValue=0)
    lab = cv2.warpAffine(labels.astype(np.float32), m, (nw, nh), flags=cv2.INTER_NEAREST, borderValue=0)
    return _from_code(code), lab.astype(np.int32)


def downsample(data, labels, factor):
    """Block-reduce by an integer factor: a block is a wall if any cell is, else free if any
    cell is free, else unknown (walls survive, as in a SLAM map); labels take the block's
    most common non-zero label among its free cells."""
    if factor == 1:
        return data, labels
    h, w = data.shape
    H, W = h // factor, w // factor
    d = data[:H * factor, :W * factor].reshape(H, factor, W, factor)
    occ = (d >= 65).any(axis=(1, 3))
    free = (d == 0).any(axis=(1, 3))
    out = np.full((H, W), -1, np.int8)
    out[free] = 0
    out[occ] = 100
    lab = labels[factor // 2:H * factor:factor, factor // 2:W * factor:factor][:H, :W].copy()
    lab[out != 0] = 0
    return out, lab

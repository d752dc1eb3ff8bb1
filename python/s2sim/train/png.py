"""A loss-curve PNG without matplotlib (not in s2sim's Debian package list): numpy + zlib.

``plot_losses`` draws the training loss (blue) and the validation loss (red, with a dot per
evaluation) against the step, on a log10 y axis with a grey line at every power of ten. There is
no text: the numbers are in the CSV beside the picture.
"""

from __future__ import annotations

import math
import struct
import zlib
from pathlib import Path
from typing import Sequence, Union

import numpy as np

WHITE = (255, 255, 255)
GREY = (215, 215, 215)
BLACK = (0, 0, 0)
BLUE = (31, 119, 180)
RED = (214, 39, 40)


def encode_png(rgb: np.ndarray) -> bytes:
    """An 8-bit RGB PNG of an (H, W, 3) uint8 array."""
    image = np.ascontiguousarray(rgb, dtype=np.uint8)
    if image.ndim != 3 or image.shape[2] != 3:
        raise ValueError(f"encode_png: expected (H, W, 3), got {image.shape}")
    height, width = image.shape[:2]
    raw = np.concatenate([np.zeros((height, 1), dtype=np.uint8), image.reshape(height, width * 3)], axis=1)

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw.tobytes(), 9)) + chunk(b"IEND", b"")


def _line(canvas: np.ndarray, x0: float, y0: float, x1: float, y1: float, color: tuple[int, int, int]) -> None:
    steps = int(max(abs(x1 - x0), abs(y1 - y0))) + 1
    xs = np.rint(np.linspace(x0, x1, steps + 1)).astype(int)
    ys = np.rint(np.linspace(y0, y1, steps + 1)).astype(int)
    keep = (xs >= 0) & (xs < canvas.shape[1]) & (ys >= 0) & (ys < canvas.shape[0])
    canvas[ys[keep], xs[keep]] = color


def plot_losses(
    path: Union[str, Path],
    train: Sequence[tuple[int, float]],
    val: Sequence[tuple[int, float]] = (),
    width: int = 800,
    height: int = 400,
) -> None:
    """Writes the loss-curve PNG; non-positive or non-finite losses are left out."""
    canvas = np.full((height, width, 3), WHITE, dtype=np.uint8)
    left, right, top, bottom = 40, width - 15, 15, height - 30
    points = [(s, v) for s, v in list(train) + list(val) if math.isfinite(v) and v > 0]
    if points:
        steps = [s for s, _ in points]
        logs = [math.log10(v) for _, v in points]
        s_lo, s_hi = min(steps), max(max(steps), min(steps) + 1)
        y_lo, y_hi = math.floor(min(logs)), math.ceil(max(logs))
        if y_hi == y_lo:
            y_hi += 1

        def to_px(step: float, value: float) -> tuple[float, float]:
            fx = (step - s_lo) / (s_hi - s_lo)
            fy = (math.log10(value) - y_lo) / (y_hi - y_lo)
            return left + fx * (right - left), bottom - fy * (bottom - top)

        for decade in range(y_lo, y_hi + 1):
            y = bottom - (decade - y_lo) / (y_hi - y_lo) * (bottom - top)
            _line(canvas, left, y, right, y, GREY)
        for series, color, dots in ((train, BLUE, False), (val, RED, True)):
            good = [(s, v) for s, v in series if math.isfinite(v) and v > 0]
            pixels = [to_px(s, v) for s, v in good]
            for (xa, ya), (xb, yb) in zip(pixels, pixels[1:]):
                _line(canvas, xa, ya, xb, yb, color)
            if dots or len(pixels) == 1:
                for x, y in pixels:
                    xi, yi = int(round(x)), int(round(y))
                    canvas[max(yi - 2, 0) : yi + 3, max(xi - 2, 0) : xi + 3] = color
    _line(canvas, left, top, left, bottom, BLACK)
    _line(canvas, left, bottom, right, bottom, BLACK)
    Path(path).write_bytes(encode_png(canvas))

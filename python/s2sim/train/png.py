"""A loss-curve PNG without matplotlib (not in s2sim's Debian package list): numpy + zlib.

``plot_losses`` draws the training loss (blue) and the validation loss (red, with a dot per
evaluation) against the step, on a log10 y axis with a grey line and a label at every power of
ten, the first, middle and last step under the x axis, and a legend. The text is drawn with a
built-in 5 x 7 pixel font of the few characters the labels use; the exact numbers are in the CSV
beside the picture.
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


# 5 x 7 glyphs, one string per row, "#" set.
_GLYPHS: dict[str, tuple[str, ...]] = {
    "0": (" ### ", "#   #", "#  ##", "# # #", "##  #", "#   #", " ### "),
    "1": ("  #  ", " ##  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "),
    "2": (" ### ", "#   #", "    #", "   # ", "  #  ", " #   ", "#####"),
    "3": ("#####", "   # ", "  #  ", "   # ", "    #", "#   #", " ### "),
    "4": ("   # ", "  ## ", " # # ", "#  # ", "#####", "   # ", "   # "),
    "5": ("#####", "#    ", "#### ", "    #", "    #", "#   #", " ### "),
    "6": ("  ## ", " #   ", "#    ", "#### ", "#   #", "#   #", " ### "),
    "7": ("#####", "    #", "   # ", "  #  ", " #   ", " #   ", " #   "),
    "8": (" ### ", "#   #", "#   #", " ### ", "#   #", "#   #", " ### "),
    "9": (" ### ", "#   #", "#   #", " ####", "    #", "   # ", " ##  "),
    ".": ("     ", "     ", "     ", "     ", "     ", " ##  ", " ##  "),
    "-": ("     ", "     ", "     ", "#####", "     ", "     ", "     "),
    "a": ("     ", "     ", " ### ", "    #", " ####", "#   #", " ####"),
    "e": ("     ", "     ", " ### ", "#   #", "#####", "#    ", " ### "),
    "i": ("  #  ", "     ", " ##  ", "  #  ", "  #  ", "  #  ", " ### "),
    "l": (" ##  ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "),
    "n": ("     ", "     ", "# ## ", "##  #", "#   #", "#   #", "#   #"),
    "o": ("     ", "     ", " ### ", "#   #", "#   #", "#   #", " ### "),
    "p": ("     ", "     ", "#### ", "#   #", "#### ", "#    ", "#    "),
    "r": ("     ", "     ", "# ## ", "##  #", "#    ", "#    ", "#    "),
    "s": ("     ", "     ", " ####", "#    ", " ### ", "    #", "#### "),
    "t": (" #   ", " #   ", "#### ", " #   ", " #   ", " #  #", "  ## "),
    "v": ("     ", "     ", "#   #", "#   #", "#   #", " # # ", "  #  "),
    " ": ("     ",) * 7,
}
_SCALE = 2  # pixels per font pixel
CHAR_W = 6 * _SCALE  # glyph + one column of space
CHAR_H = 7 * _SCALE


def decade_label(exponent: int) -> str:
    """The label of 10**exponent: "1000", "1", "0.01", or "1e-5" / "1e6" beyond four digits."""
    if 0 <= exponent <= 4:
        return str(10**exponent)
    if -3 <= exponent < 0:
        return f"{10.0**exponent:.{-exponent}f}"
    return f"1e{exponent}"


def draw_text(canvas: np.ndarray, x: int, y: int, text: str, color: tuple[int, int, int]) -> None:
    """Draws text with its top-left corner at (x, y); pixels off the canvas are dropped."""
    for k, char in enumerate(text):
        glyph = _GLYPHS.get(char)
        if glyph is None:
            raise ValueError(f"draw_text: no glyph for {char!r}")
        for row, bits in enumerate(glyph):
            for col, bit in enumerate(bits):
                if bit != "#":
                    continue
                y0, x0 = y + row * _SCALE, x + k * CHAR_W + col * _SCALE
                if 0 <= y0 and y0 + _SCALE <= canvas.shape[0] and 0 <= x0 and x0 + _SCALE <= canvas.shape[1]:
                    canvas[y0 : y0 + _SCALE, x0 : x0 + _SCALE] = color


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
    left, right, top, bottom = 8 + 6 * CHAR_W, width - 15, 15 + CHAR_H, height - 20 - 2 * CHAR_H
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
            label = decade_label(decade)
            draw_text(canvas, left - 6 - len(label) * CHAR_W, int(round(y)) - CHAR_H // 2, label, BLACK)
        for step in sorted({s_lo, (s_lo + s_hi) // 2, s_hi}):
            x, _ = to_px(step, 10.0**y_lo)
            label = str(step)
            x_text = min(int(round(x)) - len(label) * CHAR_W // 2, width - 2 - len(label) * CHAR_W)
            draw_text(canvas, x_text, bottom + 6, label, BLACK)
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
    draw_text(canvas, 8, 4, "loss", BLACK)
    draw_text(canvas, (left + right - 4 * CHAR_W) // 2, height - 8 - CHAR_H, "step", BLACK)
    draw_text(canvas, right - 10 * CHAR_W, 4, "train", BLUE)
    draw_text(canvas, right - 3 * CHAR_W, 4, "val", RED)
    Path(path).write_bytes(encode_png(canvas))

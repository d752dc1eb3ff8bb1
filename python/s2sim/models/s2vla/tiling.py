"""InternVL's dynamic high-resolution tiling of the CAM_F0 image (S2-VLA's visual input).

The grid rule is InternVL's ``dynamic_preprocess``: among all grids of ``cols x rows`` tiles with
``min_num <= cols * rows <= max_num`` (sorted by tile count), the one whose ``cols / rows`` is
closest to ``W / H`` wins; on a tie a later (larger) grid replaces it only if the image area
exceeds half the grid's area (``W * H > 0.5 * 448^2 * cols * rows``). The image is resized to
``448 cols x 448 rows``, cut into tiles row-major, and, when there is more than one tile, a
448x448 thumbnail of the whole image is appended last. A 1920x1080 CAM_F0 with ``max_num >= 8``
gives the 4x2 grid: 8 tiles + thumbnail = 9 patches, which S2-VLA's spatial stream hard-codes.

Resizing is bicubic with antialiasing in torch, rounded back to uint8 like PIL's resize (PIL is
not a dependency here): values differ from PIL's by at most a level or two, not bit-exactly.
Tiles are ImageNet-normalised (``(x / 255 - mean) / std``).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch
import torch.nn.functional as F

IMAGE_SIZE: int = 448
IMAGENET_MEAN: tuple[float, float, float] = (0.485, 0.456, 0.406)
IMAGENET_STD: tuple[float, float, float] = (0.229, 0.224, 0.225)


def candidate_grids(min_num: int, max_num: int) -> list[tuple[int, int]]:
    """InternVL's ``target_ratios``: (cols, rows) grids with min_num..max_num tiles, by tile count.

    Built as a set and stably sorted by tile count, like InternVL, so grids with the same count
    keep CPython's (deterministic, for small int tuples) set order.
    """
    if not 1 <= min_num <= max_num:
        raise ValueError(f"tiling: need 1 <= min_num <= max_num, got {min_num}..{max_num}")
    grids = set(
        (i, j)
        for n in range(min_num, max_num + 1)
        for i in range(1, n + 1)
        for j in range(1, n + 1)
        if min_num <= i * j <= max_num
    )
    return sorted(grids, key=lambda grid: grid[0] * grid[1])


def choose_grid(width: int, height: int, min_num: int = 1, max_num: int = 12,
                image_size: int = IMAGE_SIZE) -> tuple[int, int]:
    """The (cols, rows) grid InternVL picks for a ``width x height`` image."""
    if width < 1 or height < 1:
        raise ValueError(f"tiling: image size {width}x{height} must be positive")
    aspect = width / height
    area = width * height
    best_diff = float("inf")
    best = (1, 1)
    for cols, rows in candidate_grids(min_num, max_num):
        diff = abs(aspect - cols / rows)
        if diff < best_diff:
            best_diff = diff
            best = (cols, rows)
        elif diff == best_diff and area > 0.5 * image_size * image_size * cols * rows:
            best = (cols, rows)
    return best


def num_patches(width: int, height: int, min_num: int = 1, max_num: int = 12) -> int:
    """How many 448x448 patches (tiles plus thumbnail) the image becomes."""
    cols, rows = choose_grid(width, height, min_num, max_num)
    return cols * rows + (1 if cols * rows > 1 else 0)


def _resize_uint8(image_chw: torch.Tensor, height: int, width: int) -> torch.Tensor:
    """Bicubic antialiased resize of a float (3, H, W) image in 0..255, rounded like uint8."""
    if tuple(image_chw.shape[-2:]) == (height, width):
        return image_chw
    out = F.interpolate(image_chw[None], size=(height, width), mode="bicubic",
                        align_corners=False, antialias=True)[0]
    return out.round_().clamp_(0.0, 255.0)


def normalize(tiles_0_255: torch.Tensor) -> torch.Tensor:
    """ImageNet normalisation of (..., 3, H, W) values in 0..255 (ToTensor + Normalize)."""
    mean = torch.tensor(IMAGENET_MEAN, dtype=torch.float32, device=tiles_0_255.device).view(3, 1, 1)
    std = torch.tensor(IMAGENET_STD, dtype=torch.float32, device=tiles_0_255.device).view(3, 1, 1)
    return (tiles_0_255 / 255.0 - mean) / std


def dynamic_tiles(image: Any, min_num: int = 1, max_num: int = 12,
                  image_size: int = IMAGE_SIZE) -> torch.Tensor:
    """An (H, W, 3) uint8 RGB image -> (N, 3, 448, 448) float32 ImageNet-normalised patches."""
    array = np.asarray(image)
    if array.ndim != 3 or array.shape[2] != 3 or array.dtype != np.uint8:
        raise ValueError(f"tiling: expected an (H, W, 3) uint8 RGB image, got {array.dtype} {array.shape}")
    height, width = array.shape[:2]
    cols, rows = choose_grid(width, height, min_num, max_num, image_size)
    chw = torch.from_numpy(np.array(array, copy=True)).permute(2, 0, 1).to(torch.float32)  # may be read-only
    resized = _resize_uint8(chw, rows * image_size, cols * image_size)
    tiles = [
        resized[:, r * image_size:(r + 1) * image_size, c * image_size:(c + 1) * image_size]
        for r in range(rows)
        for c in range(cols)
    ]
    if len(tiles) > 1:
        tiles.append(_resize_uint8(chw, image_size, image_size))
    return normalize(torch.stack(tiles))


def tiles_uint8(image: Any, min_num: int = 1, max_num: int = 12, image_size: int = IMAGE_SIZE,
                pool: int = 1) -> np.ndarray:
    """The patches before normalisation, (N, 3, S, S) uint8, for training samples (``cam_f0_tiles``).

    ``pool`` > 1 average-pools them (``tiny`` sees 448 / 4 = 112 px tiles anyway, so its samples
    can be 16x smaller); normalisation is per-channel affine, so pooling before it is the same
    up to the uint8 rounding.
    """
    tiles = dynamic_tiles(image, min_num, max_num, image_size)
    mean = torch.tensor(IMAGENET_MEAN).view(3, 1, 1)
    std = torch.tensor(IMAGENET_STD).view(3, 1, 1)
    raw = (tiles * std + mean) * 255.0
    if pool > 1:
        raw = F.avg_pool2d(raw, pool)
    return raw.round().clamp(0, 255).to(torch.uint8).numpy()

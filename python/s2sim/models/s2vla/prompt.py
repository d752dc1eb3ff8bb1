"""S2-VLA's text input and the text-decoding baseline's target, plus ``tiny``'s tokenizer.

S2-VLA trains on ReCogDrive's data, so the prompt is ReCogDrive's NAVSIM prompt: the image, the
last four ego poses and the driving command as text, then the output requirements. Numbers are
written ``{n:+.2f}``, and ``0.0`` when ``|n| < 0.01``; the command is ``turn left``,
``go straight``, ``turn right`` or ``unknown``. The text-decoding baseline (Table II, first row)
answers ``[PT, (x, y, heading), ...]`` in the same number format.

``TinyTokenizer`` is deterministic and needs no files: the prompt's words are one token each,
everything else (digits, signs, punctuation, unknown words) is one token per character, and
whitespace is dropped (nothing downstream needs it: the decoder only reads numbers back).
"""

from __future__ import annotations

import re
from typing import Sequence

import numpy as np

IMG_CONTEXT = "<IMG_CONTEXT>"
IMG_START = "<img>"
IMG_END = "</img>"
PAD = "<pad>"
EOS = "<eos>"
COMMAND_TEXT: tuple[str, ...] = ("turn left", "go straight", "turn right", "unknown")

_PROMPT_HEAD = (
    "As an autonomous driving system, predict the vehicle's trajectory based on:\n"
    "1. Visual perception from front camera view\n"
    "2. Historical motion context (last 4 timesteps):"
)
_PROMPT_TAIL = (
    "\nOutput requirements:\n"
    "- Predict 8 future trajectory points\n"
    "- Each point format: (x:float, y:float, heading:float)\n"
    "- Use [PT, ...] to encapsulate the trajectory\n"
    "- Maintain numerical precision to 2 decimal places"
)
_NUMBER = re.compile(r"[+-]?\d+(?:\.\d+)?")
_TOKEN = re.compile(r"<[^<>\s]+>|[A-Za-z]+|\S")


def format_number(value: float) -> str:
    """ReCogDrive's number format."""
    return "0.0" if abs(value) < 0.01 else f"{value:+.2f}"


def command_text(one_hot: np.ndarray) -> str:
    """The navigation command in words, from NAVSIM's 4-way one-hot (left, straight, right, unknown)."""
    array = np.asarray(one_hot, dtype=np.float32).reshape(-1)
    if array.shape != (4,):
        raise ValueError(f"driving_command: expected 4 values, got shape {np.shape(one_hot)}")
    return COMMAND_TEXT[int(np.argmax(array))] if array.max() > 0 else COMMAND_TEXT[3]


def prompt_text(history_poses: np.ndarray, one_hot_command: np.ndarray, num_image_tokens: int) -> str:
    """The full prompt; ``<image>`` already expanded to ``<img>`` + N ``<IMG_CONTEXT>`` + ``</img>``."""
    poses = np.asarray(history_poses, dtype=np.float64)
    if poses.ndim != 2 or poses.shape[1] != 3:
        raise ValueError(f"ego history: expected (frames, 3) poses, got shape {poses.shape}")
    lines = [
        f"   - t-{len(poses) - 1 - i}: ({format_number(x)}, {format_number(y)}, {format_number(h)})"
        for i, (x, y, h) in enumerate(poses)
    ]
    command = command_text(one_hot_command).upper()
    image = IMG_START + IMG_CONTEXT * num_image_tokens + IMG_END
    return (f"{image}\n{_PROMPT_HEAD}\n" + "\n".join(lines)
            + f"\n3. Active navigation command: [{command}]" + _PROMPT_TAIL)


def trajectory_text(poses: np.ndarray) -> str:
    """The text-decoding baseline's answer for (num_poses, 3) poses."""
    points = ", ".join(f"({format_number(x)}, {format_number(y)}, {format_number(h)})"
                       for x, y, h in np.asarray(poses, dtype=np.float64))
    return f"[PT, {points}]"


def parse_trajectory(text: str, num_poses: int) -> tuple[np.ndarray, bool]:
    """(num_poses, 3) poses read back from decoded text, and whether all of them were there.

    Missing numbers repeat the last complete pose (the origin if none), so an untrained or
    truncated answer still yields a trajectory; the flag says it was incomplete.
    """
    body = text.split("PT", 1)[1] if "PT" in text else text
    numbers = [float(n) for n in _NUMBER.findall(body)]
    complete = len(numbers) >= 3 * num_poses
    poses = np.zeros((num_poses, 3), dtype=np.float32)
    have = min(len(numbers) // 3, num_poses)
    if have:
        poses[:have] = np.asarray(numbers[:3 * have], dtype=np.float32).reshape(have, 3)
        poses[have:] = poses[have - 1]
    return poses, complete


class TinyTokenizer:
    """A fixed, file-free tokenizer for the ``tiny`` configuration (see the module docstring)."""

    SPECIALS: tuple[str, ...] = (PAD, EOS, IMG_START, IMG_END, IMG_CONTEXT, "<unk>")

    def __init__(self) -> None:
        words = sorted(set(re.findall(r"[A-Za-z]+", _PROMPT_HEAD + _PROMPT_TAIL + " ".join(COMMAND_TEXT).upper()
                                      + " PT t")))
        chars = [chr(c) for c in range(33, 127)]
        vocab = list(self.SPECIALS) + [w for w in words if len(w) > 1] + chars
        self._ids = {token: i for i, token in enumerate(vocab)}
        self._tokens = vocab
        self.pad_id = self._ids[PAD]
        self.eos_id = self._ids[EOS]
        self.img_context_id = self._ids[IMG_CONTEXT]

    @property
    def vocab_size(self) -> int:
        return len(self._tokens)

    def encode(self, text: str) -> list[int]:
        ids: list[int] = []
        for token in _TOKEN.findall(text):
            if token in self._ids:
                ids.append(self._ids[token])
            else:  # unknown words and tags fall back to characters
                ids.extend(self._ids.get(c, self._ids["<unk>"]) for c in token)
        return ids

    def decode(self, ids: Sequence[int]) -> str:
        parts = []
        for i in ids:
            token = self._tokens[int(i)] if 0 <= int(i) < len(self._tokens) else "<unk>"
            if token in (PAD, EOS):
                continue
            parts.append(f" {token} " if len(token) > 1 else token)
        return "".join(parts)

"""S2-VLA's parts without the network: InternVL tiling, the prompt and tokenizer, the exact
Hungarian matching and the losses (s2sim.models.s2vla)."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from s2sim.models.s2vla import losses  # noqa: E402
from s2sim.models.s2vla.config import S2VLAConfig, named_config, with_ablation  # noqa: E402
from s2sim.models.matching import linear_sum_assignment  # noqa: E402
from s2sim.models.s2vla.prompt import (  # noqa: E402
    TinyTokenizer,
    command_text,
    format_number,
    parse_trajectory,
    prompt_text,
    trajectory_text,
)
from s2sim.models.s2vla.tiling import IMAGENET_MEAN, IMAGENET_STD, choose_grid, dynamic_tiles, num_patches  # noqa: E402

torch.set_num_threads(1)


@pytest.mark.parametrize("width, height, max_num, grid, patches", [
    (1920, 1080, 12, (4, 2), 9),  # nuPlan CAM_F0: 8 tiles + thumbnail, S2-VLA's N_patch
    (1920, 1080, 8, (4, 2), 9),
    (1920, 1080, 6, (2, 1), 3),  # 4x2 is not a candidate with 6 tiles
    (1600, 900, 12, (4, 2), 9),
    (960, 540, 12, (2, 1), 3),  # 2:1 and 4:2 tie; 518,400 px < 0.5 * 448^2 * 8 keeps 2x1
    (1024, 256, 12, (4, 1), 5),  # TransFuser's stitched camera
    (448, 448, 12, (1, 1), 1),  # one tile: no thumbnail
    (1080, 1920, 12, (2, 4), 9),  # portrait
    (3000, 1000, 12, (6, 2), 13),  # 3:1 ties with 6:2; 3 Mpx > 0.5 * 448^2 * 12 takes the larger
    (3000, 1000, 11, (3, 1), 4),
])
def test_tile_grid_is_internvls_closest_aspect_ratio(width: int, height: int, max_num: int,
                                                     grid: tuple[int, int], patches: int) -> None:
    assert choose_grid(width, height, 1, max_num) == grid
    assert num_patches(width, height, 1, max_num) == patches


def test_min_num_limits_the_candidates() -> None:
    # With 9..12 tiles the closest ratio to 16:9 is 4:3 (diff 0.44; 5:2 is 0.72 away).
    assert choose_grid(1920, 1080, 9, 12) == (4, 3)
    with pytest.raises(ValueError, match="min_num <= max_num"):
        choose_grid(1920, 1080, 5, 4)


def test_tiles_are_row_major_crops_with_imagenet_normalisation() -> None:
    # 1792x896 is exactly the 4x2 grid: tiles are crops without resampling.
    image = np.zeros((896, 1792, 3), dtype=np.uint8)
    for k in range(8):
        r, c = divmod(k, 4)
        image[r * 448:(r + 1) * 448, c * 448:(c + 1) * 448] = (10 * (k + 1), 128, 255)
    tiles = dynamic_tiles(image)
    assert tiles.shape == (9, 3, 448, 448) and tiles.dtype == torch.float32
    for k in range(8):
        expected = [(10 * (k + 1) / 255 - IMAGENET_MEAN[0]) / IMAGENET_STD[0],
                    (128 / 255 - IMAGENET_MEAN[1]) / IMAGENET_STD[1],
                    (255 / 255 - IMAGENET_MEAN[2]) / IMAGENET_STD[2]]
        np.testing.assert_allclose(tiles[k].amax(dim=(1, 2)).numpy(), expected, atol=1e-6)
        np.testing.assert_allclose(tiles[k].amin(dim=(1, 2)).numpy(), expected, atol=1e-6)
    assert float(tiles[0, 1, 0, 0]) == pytest.approx(0.2052, abs=1e-4)  # (128/255 - 0.456) / 0.224
    # The thumbnail is the whole image squashed: its top-left is tile 0's value, bottom-right tile 7's.
    assert float(tiles[8, 0, 5, 5]) == pytest.approx(float(tiles[0, 0, 0, 0]), abs=1e-6)
    assert float(tiles[8, 0, -5, -5]) == pytest.approx(float(tiles[7, 0, 0, 0]), abs=1e-6)
    with pytest.raises(ValueError, match=r"expected an \(H, W, 3\) uint8 RGB image"):
        dynamic_tiles(np.zeros((10, 10), dtype=np.uint8))


def test_prompt_numbers_command_and_tokenizer() -> None:
    assert [format_number(v) for v in (0.004, -0.009, 1.234, -0.5, 12.0)] == ["0.0", "0.0", "+1.23", "-0.50", "+12.00"]
    assert command_text(np.array([0, 0, 1, 0])) == "turn right"
    assert command_text(np.zeros(4)) == "unknown"
    history = np.array([[-4.5, 0.2, 0.01], [-3.0, 0.1, 0.0], [-1.5, 0.0, 0.0], [0.0, 0.0, 0.0]])
    text = prompt_text(history, np.array([1, 0, 0, 0]), 144)
    assert "   - t-3: (-4.50, +0.20, +0.01)\n" in text and "   - t-0: (0.0, 0.0, 0.0)\n" in text
    assert "3. Active navigation command: [TURN LEFT]\n" in text
    tokenizer = TinyTokenizer()
    ids = tokenizer.encode(text)
    assert ids.count(tokenizer.img_context_id) == 144
    assert tokenizer.vocab_size == 147 and TinyTokenizer().encode(text) == ids  # fixed, deterministic
    poses = np.array([[2.0 * i, 0.25 * i, -0.03 * i] for i in range(1, 9)], dtype=np.float32)
    answer = trajectory_text(poses)
    assert answer.startswith("[PT, (+2.00, +0.25, -0.03), (+4.00, +0.50, -0.06)")
    decoded, complete = parse_trajectory(tokenizer.decode(tokenizer.encode(answer)), 8)
    assert complete
    np.testing.assert_allclose(decoded, poses, atol=0.006)
    truncated, complete = parse_trajectory("[PT, (+1.00, +0.10, 0.0), (+2.00, +0.20, 0.0), (+3.0", 8)
    assert not complete
    np.testing.assert_allclose(truncated[1:], np.tile([[2.0, 0.2, 0.0]], (7, 1)), atol=1e-6)
    assert parse_trajectory("garbage", 8)[0].tolist() == [[0.0, 0.0, 0.0]] * 8


def test_hungarian_on_hand_made_matrices() -> None:
    cost = np.array([[4.0, 1.0, 3.0], [2.0, 0.0, 5.0], [3.0, 2.0, 2.0]])
    rows, cols = linear_sum_assignment(cost)
    # The greedy choice (row 1 -> col 1 at 0) is not optimal: 1 + 2 + 2 = 5 beats 0 + 3 + ... .
    assert rows.tolist() == [0, 1, 2] and cols.tolist() == [1, 0, 2] and cost[rows, cols].sum() == 5.0
    wide = np.array([[10.0, 1.0, 7.0, 3.0], [2.0, 8.0, 1.5, 9.0]])
    assert [r.tolist() for r in linear_sum_assignment(wide)] == [[0, 1], [1, 2]]
    tall = wide.T  # 4 queries, 2 ground truths: only 2 pairs, rows in order
    assert [r.tolist() for r in linear_sum_assignment(tall)] == [[1, 2], [0, 1]]
    assert [r.tolist() for r in linear_sum_assignment(np.zeros((3, 0)))] == [[], []]
    with pytest.raises(ValueError, match="NaN or infinite"):
        linear_sum_assignment(np.array([[np.nan]]))
    rng = np.random.default_rng(5)
    for _ in range(40):  # against brute force
        n, m = (int(v) for v in rng.integers(1, 6, size=2))
        matrix = rng.integers(0, 6, size=(n, m)).astype(float)
        rows, cols = linear_sum_assignment(matrix)
        k = min(n, m)
        best = min(sum(matrix[i, j] for i, j in zip(chosen, perm))
                   for chosen in itertools.combinations(range(n), k) for perm in itertools.permutations(range(m), k))
        assert len(set(rows.tolist())) == len(set(cols.tolist())) == k
        assert matrix[rows, cols].sum() == best


def test_agent_losses_match_permuted_queries_exactly() -> None:
    config = S2VLAConfig()
    target = torch.zeros(1, 30, 5)
    target[0, :3] = torch.tensor([[10.0, 2.0, 0.1, 4.5, 1.9], [5.0, -3.0, 1.0, 4.0, 1.8], [20.0, 8.0, -2.0, 0.5, 0.5]])
    valid = (torch.arange(30) < 3).float()[None]
    boxes = torch.full((1, 30, 5), 50.0)
    boxes[0, 17], boxes[0, 4], boxes[0, 25] = target[0, 0], target[0, 1], target[0, 2]
    logits = torch.full((1, 30), -20.0)
    logits[0, [4, 17, 25]] = 20.0
    l1, bce = losses.agent_losses(boxes, logits, target, valid, config)
    assert float(l1) == 0.0 and float(bce) < 1e-8
    logits[0, 17] = 0.0  # one matched query unsure: BCE = log(2) / 30
    boxes[0, 4, 0] += 1.5  # one coordinate 1.5 m off: L1 = 1.5 / (3 boxes x 5 values)
    l1, bce = losses.agent_losses(boxes, logits, target, valid, config)
    assert float(l1) == pytest.approx(0.1) and float(bce) == pytest.approx(math.log(2) / 30, rel=1e-5)


def test_map_cross_entropy_weights_and_smoothness() -> None:
    target = torch.zeros(1, 128, 256, dtype=torch.long)
    target[0, :64] = 1  # half the pixels class 1
    weights = torch.tensor([2.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0])
    uniform = torch.zeros(1, 7, 128, 256)
    # mean of omega_c * log(7): (2 + 1) / 2 * log 7
    assert float(losses.map_cross_entropy(uniform, target, weights)) == pytest.approx(1.5 * math.log(7), rel=1e-6)
    steady = torch.tensor([[[1.0 * k, 0.0, 0.0] for k in range(1, 9)]])  # 2 m/s from the origin: no a, no j
    assert float(losses.smoothness(steady, 0.5)) == 0.0
    stop = steady.clone()
    stop[0, 4:, 0] = 4.0  # stops dead after 2 s: a = -4 m/s^2 once, jerk -8 then +8 m/s^3
    # SmoothL1 is |x| - 0.5 beyond 1: 3.5 over 7 x 2 accelerations, 2 x 7.5 over 6 x 2 jerks
    assert float(losses.smoothness(stop, 0.5)) == pytest.approx(3.5 / 14 + 15.0 / 12, rel=1e-6)


def test_config_switches_and_validation() -> None:
    assert [with_ablation(S2VLAConfig(), a).ablation for a in ("text", "semantic", "spatial", "full")] == [
        "text", "semantic", "spatial", "full"]
    assert not named_config("tiny", "semantic").spatial_stream and not named_config("tiny", "spatial").aux_heads
    big = named_config("internvl3-2b")
    assert (big.tokens_per_tile, big.llm_dim, big.llm_layers, big.vit_dim, big.grid_side) == (256, 1536, 28, 1024, 24)
    assert named_config("tiny").tokens_per_tile == 16
    with pytest.raises(ValueError, match="spatial_stream needs action_queries"):
        S2VLAConfig(action_queries=False).validate()
    with pytest.raises(ValueError, match="not a square grid"):
        S2VLAConfig(num_visual_queries=32).validate()
    with pytest.raises(ValueError, match="unknown key"):
        S2VLAConfig.from_dict({"backbone": "tiny", "colour": "red"})
    with pytest.raises(ValueError, match="ablation 'best'"):
        named_config("tiny", "best")

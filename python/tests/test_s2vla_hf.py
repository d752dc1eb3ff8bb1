"""S2-VLA's ``transformers`` loading path (``internvl3-2b`` with ``internvl_path``), wired to a fake
``transformers`` module: the real library and InternVL3-2B's weights are not available offline, so
this checks only that the loader calls the InternVL/Qwen2 interfaces it documents
(``vision_model.embeddings`` / ``.encoder``, ``mlp1``, ``language_model.model`` with hidden states
and a KV cache, ``lm_head``, the tokenizer's ``<IMG_CONTEXT>``), at toy sizes."""

from __future__ import annotations

import sys
import types
from types import SimpleNamespace
from typing import Any

import pytest

torch = pytest.importorskip("torch")
from torch import nn  # noqa: E402

from conftest import make_input  # noqa: E402
from s2sim.models.s2vla.backbone import LanguageModel, Projector  # noqa: E402
from s2sim.models.s2vla.config import S2VLAConfig, named_config  # noqa: E402
from s2sim.models.s2vla.features import collate, sample_from_input  # noqa: E402
from s2sim.models.s2vla.model import S2VLA  # noqa: E402
from s2sim.models.s2vla.prompt import TinyTokenizer  # noqa: E402

torch.set_num_threads(1)
VIT, LLM = 16, 32


class FakeEmbeddings(nn.Module):
    def __init__(self) -> None:
        super().__init__()
        self.patch_embedding = nn.Conv2d(3, VIT, 56, 56)
        self.class_embedding = nn.Parameter(torch.zeros(1, 1, VIT))

    def forward(self, pixel_values: torch.Tensor) -> torch.Tensor:
        patches = self.patch_embedding(pixel_values).flatten(2).transpose(1, 2)
        return torch.cat([self.class_embedding.expand(patches.shape[0], -1, -1), patches], dim=1)


class FakeEncoder(nn.Module):
    def __init__(self) -> None:
        super().__init__()
        self.mix = nn.Linear(VIT, VIT)

    def forward(self, inputs_embeds: torch.Tensor, output_hidden_states: bool, return_dict: bool) -> Any:
        assert return_dict and not output_hidden_states
        mixed = inputs_embeds + self.mix(inputs_embeds.mean(dim=1, keepdim=True))
        return SimpleNamespace(last_hidden_state=mixed)


class FakeQwen(nn.Module):
    """A decoder with HF's calling convention, built on s2sim's own stand-in."""

    def __init__(self, vocab: int) -> None:
        super().__init__()
        self.inner = LanguageModel(S2VLAConfig(llm_dim=LLM, llm_layers=2, llm_attn_dim=LLM, llm_mlp_dim=LLM), vocab)
        self.calls: list[dict[str, Any]] = []

    def forward(self, inputs_embeds: torch.Tensor, attention_mask: torch.Tensor, position_ids: torch.Tensor,
                past_key_values: Any, use_cache: bool, output_hidden_states: bool, return_dict: bool) -> Any:
        self.calls.append({"length": inputs_embeds.shape[1], "cached": past_key_values is not None,
                           "mask": attention_mask.dtype})
        hidden, cache = self.inner(inputs_embeds, attention_mask.bool(), position_ids, past_key_values)
        return SimpleNamespace(hidden_states=tuple(hidden), past_key_values=cache)


class FakeCausalLM(nn.Module):
    def __init__(self, vocab: int) -> None:
        super().__init__()
        self.model = FakeQwen(vocab)
        self.lm_head = nn.Linear(LLM, vocab)
        self.config = SimpleNamespace(hidden_size=LLM, num_hidden_layers=2)

    def get_input_embeddings(self) -> nn.Module:
        return self.model.inner.tokens


class FakeTokenizer:
    def __init__(self) -> None:
        self.tiny = TinyTokenizer()
        self.pad_token_id = None  # Qwen's tokenizer may have none: the EOS id is used
        self.eos_token_id = self.tiny.eos_id

    def __call__(self, text: str, add_special_tokens: bool) -> dict[str, list[int]]:
        assert not add_special_tokens
        return {"input_ids": self.tiny.encode(text)}

    def __len__(self) -> int:
        return self.tiny.vocab_size

    def convert_tokens_to_ids(self, token: str) -> int:
        assert token == "<IMG_CONTEXT>"
        return self.tiny.img_context_id

    def decode(self, ids: list[int], skip_special_tokens: bool) -> str:
        return self.tiny.decode(ids)


def fake_transformers(loaded: list[str]) -> types.ModuleType:
    module = types.ModuleType("transformers")

    def model_from_pretrained(path: str, torch_dtype: Any, trust_remote_code: bool, low_cpu_mem_usage: bool) -> Any:
        assert trust_remote_code
        loaded.append(path)
        vision = nn.Module()
        vision.embeddings, vision.encoder = FakeEmbeddings(), FakeEncoder()
        vision.config = SimpleNamespace(hidden_size=VIT)
        model = nn.Module()
        model.vision_model = vision
        model.mlp1 = Projector(4 * VIT, LLM)
        model.language_model = FakeCausalLM(TinyTokenizer().vocab_size)
        model.downsample_ratio = 0.5
        return model

    module.AutoModel = SimpleNamespace(from_pretrained=model_from_pretrained)
    module.AutoTokenizer = SimpleNamespace(from_pretrained=lambda path, trust_remote_code, use_fast: FakeTokenizer())
    return module


def hf_config(ablation: str) -> S2VLAConfig:
    # vit_patch 56 makes the fake ViT's 8 x 8 patches -> 16 tokens per tile; taps fit its 2 layers.
    return named_config("internvl3-2b", ablation, internvl_path="/models/InternVL3-2B", vit_patch=56, tap_layers=[1, 2],
                        adapter_dim=32, adapter_heads=2, adapter_ffn=32, spatial_dim=32, spatial_heads=2,
                        spatial_layers=1, agent_layers=1, map_channels=[8, 8, 8], text_max_new_tokens=5)


def test_transformers_path_is_wired_to_internvl_interfaces(monkeypatch: pytest.MonkeyPatch) -> None:
    loaded: list[str] = []
    monkeypatch.setitem(sys.modules, "transformers", fake_transformers(loaded))
    torch.manual_seed(0)
    model = S2VLA(hf_config("full"))
    assert loaded == ["/models/InternVL3-2B"]
    assert model.tokenizer.pad_id == model.tokenizer.eos_id  # no pad token: EOS pads
    sample = sample_from_input(make_input(with_sensors=True), model.config, model.tokenizer)
    assert int((sample["input_ids"] == model.tokenizer.img_context_id).sum()) == 9 * 16
    with torch.no_grad():
        out = model(collate([sample], model.tokenizer.pad_id))
    assert out["trajectory"].shape == (1, 8, 3) and out["bev_semantic"].shape == (1, 7, 128, 256)
    calls = model.backbone.language.model.model.calls
    assert calls == [{"length": len(sample["input_ids"]) + 64, "cached": False, "mask": torch.int64}]
    # The text baseline decodes through lm_head with the cache: one full pass, then one token a step.
    torch.manual_seed(0)
    text = S2VLA(hf_config("text"))
    with torch.no_grad():
        decoded = text(collate([sample], text.tokenizer.pad_id))
    calls = text.backbone.language.model.model.calls
    assert [c["cached"] for c in calls] == [False] + [True] * (len(calls) - 1) and 1 <= len(calls) <= 5
    assert all(c["length"] == 1 for c in calls[1:])
    assert decoded["trajectory"].shape == (1, 8, 3) and len(decoded["text"]) == 1


def test_missing_transformers_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "transformers", None)  # import fails as if not installed
    with pytest.raises(ImportError, match="internvl_path needs the 'transformers' package"):
        S2VLA(hf_config("full"))
    assert named_config("internvl3-2b").internvl_path == ""  # the default is the stand-in

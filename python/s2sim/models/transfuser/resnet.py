"""A ResNet trunk of basic blocks, returning the four stage outputs (strides 4, 8, 16, 32).

With base width 64 and blocks (3, 4, 6, 3) it is ResNet-34 without its classifier, parameter for
parameter the trunk NAVSIM gets from ``timm.create_model("resnet34", features_only=True)``
(21,284,672 parameters with an RGB stem, 21,278,400 with a 1-channel one). The module names
(``conv1``, ``bn1``, ``layer1.0.conv1``, ``layer2.0.downsample.0``, ...) are timm's, so NAVSIM
weights keep their keys. timm is not in Debian, hence this file.
"""

from __future__ import annotations

from typing import Sequence

import torch
from torch import nn


class BasicBlock(nn.Module):
    """Two 3x3 convolutions with a residual; a strided 1x1 projection when the shape changes."""

    def __init__(self, in_channels: int, channels: int, stride: int) -> None:
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, channels, 3, stride=stride, padding=1, bias=False)
        self.bn1 = nn.BatchNorm2d(channels)
        self.conv2 = nn.Conv2d(channels, channels, 3, stride=1, padding=1, bias=False)
        self.bn2 = nn.BatchNorm2d(channels)
        self.relu = nn.ReLU(inplace=True)
        self.downsample: nn.Module = nn.Identity()
        if stride != 1 or in_channels != channels:
            self.downsample = nn.Sequential(
                nn.Conv2d(in_channels, channels, 1, stride=stride, bias=False), nn.BatchNorm2d(channels)
            )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        out = self.relu(self.bn1(self.conv1(x)))
        out = self.bn2(self.conv2(out))
        return self.relu(out + self.downsample(x))


class ResNetTrunk(nn.Module):
    """``stem(x)`` then ``stage(i, x)`` for i in 0..3: TransFuser fuses after every stage."""

    def __init__(self, in_channels: int, base_width: int = 64, blocks: Sequence[int] = (3, 4, 6, 3)) -> None:
        super().__init__()
        if len(blocks) != 4 or min(blocks) < 1 or base_width < 1:
            raise ValueError(f"ResNetTrunk: need 4 stages of >= 1 block and a width >= 1, got {list(blocks)}, {base_width}")
        self.conv1 = nn.Conv2d(in_channels, base_width, 7, stride=2, padding=3, bias=False)
        self.bn1 = nn.BatchNorm2d(base_width)
        self.act1 = nn.ReLU(inplace=True)
        self.maxpool = nn.MaxPool2d(kernel_size=3, stride=2, padding=1)
        self.channels: list[int] = [base_width * 2**i for i in range(4)]
        previous = base_width
        stages = []
        for i, (width, count) in enumerate(zip(self.channels, blocks)):
            layers = [BasicBlock(previous, width, 1 if i == 0 else 2)]
            layers += [BasicBlock(width, width, 1) for _ in range(count - 1)]
            stages.append(nn.Sequential(*layers))
            previous = width
        self.layer1, self.layer2, self.layer3, self.layer4 = stages
        for module in self.modules():
            if isinstance(module, nn.Conv2d):
                nn.init.kaiming_normal_(module.weight, mode="fan_out", nonlinearity="relu")

    def stem(self, x: torch.Tensor) -> torch.Tensor:
        return self.act1(self.bn1(self.conv1(x)))

    def stage(self, index: int, x: torch.Tensor) -> torch.Tensor:
        # timm's feature extractor puts the max-pool in front of the first stage.
        if index == 0:
            return self.layer1(self.maxpool(x))
        if index == 1:
            return self.layer2(x)
        if index == 2:
            return self.layer3(x)
        return self.layer4(x)

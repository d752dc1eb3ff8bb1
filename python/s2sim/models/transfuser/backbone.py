"""TransFuser's two-trunk backbone: camera and LiDAR ResNets fused by a GPT block at each stage.

After each of the four stages both maps are pooled to their anchor grids, the LiDAR tokens are
projected to the image width (1x1 convolution), fused, projected back, upsampled bilinearly to
the stage's resolution and added to the trunks' features. The LiDAR trunk's last map (8 x 8 at
stride 32) is the planning decoder's key/value grid; a small top-down pyramid on it gives the
64 x 64 BEV features of the semantic head.
"""

from __future__ import annotations

import torch
from torch import nn
from torch.nn import functional as F

from s2sim.models.transfuser.config import TransfuserConfig
from s2sim.models.transfuser.fusion import GPT
from s2sim.models.transfuser.resnet import ResNetTrunk


class TransfuserBackbone(nn.Module):
    """``forward(camera [B, 3, 256, 1024], lidar [B, 1, 256, 256]) -> (bev_upscaled, bev_tokens)``."""

    def __init__(self, config: TransfuserConfig) -> None:
        super().__init__()
        self.config = config
        self.image_encoder = ResNetTrunk(3, config.image_base_width, config.image_blocks)
        self.lidar_encoder = ResNetTrunk(config.lidar_channels, config.lidar_base_width, config.lidar_blocks)
        self.avgpool_img = nn.AdaptiveAvgPool2d((config.img_vert_anchors, config.img_horz_anchors))
        self.avgpool_lidar = nn.AdaptiveAvgPool2d((config.lidar_vert_anchors, config.lidar_horz_anchors))
        image_channels, lidar_channels = self.image_encoder.channels, self.lidar_encoder.channels
        num_tokens = config.img_vert_anchors * config.img_horz_anchors + config.lidar_vert_anchors * config.lidar_horz_anchors
        self.transformers = nn.ModuleList(
            [
                GPT(
                    n_embd=c,
                    num_tokens=num_tokens,
                    n_layer=config.n_layer,
                    n_head=config.n_head,
                    block_exp=config.block_exp,
                    embd_pdrop=config.embd_pdrop,
                    attn_pdrop=config.attn_pdrop,
                    resid_pdrop=config.resid_pdrop,
                    init_std=config.gpt_linear_layer_init_std,
                )
                for c in image_channels
            ]
        )
        self.lidar_channel_to_img = nn.ModuleList(
            [nn.Conv2d(lc, ic, kernel_size=1) for lc, ic in zip(lidar_channels, image_channels)]
        )
        self.img_channel_to_lidar = nn.ModuleList(
            [nn.Conv2d(ic, lc, kernel_size=1) for lc, ic in zip(lidar_channels, image_channels)]
        )
        self.num_features = lidar_channels[3]
        channel = config.bev_features_channels
        self.relu = nn.ReLU(inplace=True)
        self.upsample = nn.Upsample(scale_factor=config.bev_upsample_factor, mode="bilinear", align_corners=False)
        pyramid = config.lidar_resolution // config.bev_down_sample_factor
        self.upsample2 = nn.Upsample(size=(pyramid, pyramid), mode="bilinear", align_corners=False)
        self.up_conv5 = nn.Conv2d(channel, channel, (3, 3), padding=1)
        self.up_conv4 = nn.Conv2d(channel, channel, (3, 3), padding=1)
        self.c5_conv = nn.Conv2d(self.num_features, channel, (1, 1))

    def _fuse(self, image: torch.Tensor, lidar: torch.Tensor, index: int) -> tuple[torch.Tensor, torch.Tensor]:
        image_tokens = self.avgpool_img(image)
        lidar_tokens = self.lidar_channel_to_img[index](self.avgpool_lidar(lidar))
        image_tokens, lidar_tokens = self.transformers[index](image_tokens, lidar_tokens)
        lidar_tokens = self.img_channel_to_lidar[index](lidar_tokens)
        image_tokens = F.interpolate(image_tokens, size=(image.shape[2], image.shape[3]), mode="bilinear", align_corners=False)
        lidar_tokens = F.interpolate(lidar_tokens, size=(lidar.shape[2], lidar.shape[3]), mode="bilinear", align_corners=False)
        return image + image_tokens, lidar + lidar_tokens

    def forward(self, camera: torch.Tensor, lidar: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        image_features = self.image_encoder.stem(camera)
        lidar_features = self.lidar_encoder.stem(lidar)
        for i in range(4):
            image_features = self.image_encoder.stage(i, image_features)
            lidar_features = self.lidar_encoder.stage(i, lidar_features)
            image_features, lidar_features = self._fuse(image_features, lidar_features, i)
        p5 = self.relu(self.c5_conv(lidar_features))
        p4 = self.relu(self.up_conv5(self.upsample(p5)))
        p3 = self.relu(self.up_conv4(self.upsample2(p4)))
        return p3, lidar_features

"""s2sim's Python side: serve a NAVSIM-style driving policy to the simulator over a socket.

``s2sim.agent`` holds the NAVSIM-shaped types (AbstractAgent, AgentInput, Trajectory, ...),
``s2sim.protocol`` the wire format (docs/protocol.md), ``s2sim.serve`` the server and its CLI.
"""

from s2sim.agent import (
    AbstractAgent,
    AgentInput,
    Camera,
    Cameras,
    Checkpoint,
    EgoStatus,
    Lidar,
    ObjectBox,
    PrivilegedMap,
    SensorConfig,
    Trajectory,
    TrajectorySampling,
)

PROTOCOL_VERSION: int = 1

__all__ = [
    "PROTOCOL_VERSION",
    "AbstractAgent",
    "AgentInput",
    "Camera",
    "Cameras",
    "Checkpoint",
    "EgoStatus",
    "Lidar",
    "ObjectBox",
    "PrivilegedMap",
    "SensorConfig",
    "Trajectory",
    "TrajectorySampling",
]
__version__ = "0.1.0"

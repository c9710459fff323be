"""The PyBullet desk scene that stands in for the paper's robot: Panda, drawers, cabinet, cameras."""

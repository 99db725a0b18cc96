"""Gymnasium environments over the mtlhrl simulation service."""

from .client import Client, MtlhrlError
from .env import MtlhrlEnv, MtlhrlVectorEnv

__all__ = ["Client", "MtlhrlError", "MtlhrlEnv", "MtlhrlVectorEnv"]

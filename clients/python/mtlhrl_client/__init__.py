"""Gymnasium environments over the mtlhrl simulation service, and its training runs."""

from .client import Client, MtlhrlError
from .env import MtlhrlEnv, MtlhrlVectorEnv
from .runs import Policy, Run, RunEnded, Runs

__all__ = ["Client", "MtlhrlError", "MtlhrlEnv", "MtlhrlVectorEnv", "Policy", "Run", "RunEnded", "Runs"]

"""Closed-loop execution (the paper's Algorithm 2): executors, their registry, the executive."""

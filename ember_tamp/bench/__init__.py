"""Benchmarks behind ``ember-tamp bench``: each one times a naive baseline in the same run."""

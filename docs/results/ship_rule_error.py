"""How often the shipping rule ships an arm that is no better than the shipped skill.

The rule of the twenty-seventh and twenty-eighth sessions: an arm ships when it scores at least
``first`` more successes than the shipped skill on one validation draw of ``n`` trials and then at
least ``second`` more on a second, independent draw. Under the null both succeed with the same
chance p on every trial; this computes, exactly, the chance that such an arm passes both draws.

    python docs/results/ship_rule_error.py [n] [first] [second]     # defaults: 20 3 2
"""

from __future__ import annotations

import sys
from math import comb


def pass_chance(n: int, margin: int, p: float) -> float:
    """P(X - Y >= margin) for X, Y independent Binomial(n, p)."""
    pmf = [comb(n, k) * p**k * (1 - p) ** (n - k) for k in range(n + 1)]
    return sum(pmf[x] * pmf[y] for x in range(n + 1) for y in range(n + 1) if x - y >= margin)


def main() -> None:
    given = [int(a) for a in sys.argv[1:4]]
    n, first, second = given + [20, 3, 2][len(given) :]
    print(f"{n} trials a draw; an arm no better than the shipped skill passes +{first}, then +{second}:")
    print("| p (both) | first draw | second draw | both |")
    print("|---|---|---|---|")
    for p in (0.05, 0.1, 0.2, 0.35, 0.5, 0.65, 0.8):
        a, b = pass_chance(n, first, p), pass_chance(n, second, p)
        print(f"| {p:.2f} | {a:.3f} | {b:.3f} | {a * b:.3f} |")


if __name__ == "__main__":
    main()

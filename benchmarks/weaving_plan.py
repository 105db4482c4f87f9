#!/usr/bin/python3
"""A weaving plan for data/straight.json (a measurement, not a planner).

Traversals across the corridor flown as zigzags of tilted legs (steps
(+-dx, dy) metres), the k-th centred on x = x0 + k S, from offset -reach to
+reach and back in turn, joined by transits along the edges, until a
traversal's centre lies within S/2 of the path end or beyond it (at most
S/2 beyond: its band covers the end). Every coordinate is exact (the
steps are integers or rationals), so `clm verify` and `clm min-speed`
judge the plan exactly. proofs/speed_lower_bound.md ("Why the factor
sqrt(2) cannot simply go") has what it measured:

  /usr/bin/python3 benchmarks/weaving_plan.py --spacing 110 --reach 186 -o weave.json
  ./build/clm min-speed data/straight.json --plan weave.json --tol 0.05

Only straight paths along +x from the origin (data/straight.json: 3000 m).
"""

import argparse
import json
from fractions import Fraction


def weaving_legs(length, spacing, reach, dx, dy, x0):
    steps = (2 * reach) / dy
    if steps.denominator != 1:
        raise SystemExit("--reach: 2 reach must be a whole number of steps dy")
    legs = []
    position = None
    x_centre = x0
    upward = False
    while True:
        x, y = x_centre - dx / 2, (-reach if upward else reach)
        if position is not None:
            legs.append((position, (x, y)))  # the transit along the edge
        position = (x, y)
        sign = 1 if upward else -1
        for i in range(int(steps)):
            x = x + dx if i % 2 == 0 else x - dx
            y = y + sign * dy
            legs.append((position, (x, y)))
            position = (x, y)
        if x_centre + spacing / 2 >= length:
            return legs
        x_centre += spacing
        upward = not upward


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--length", default="3000", help="path length, m (default 3000)")
    parser.add_argument("--spacing", required=True, help="S: distance between traversals, m")
    parser.add_argument("--reach", required=True, help="the zigzags run from -reach to +reach, m")
    parser.add_argument("--dx", default="5", help="sideways step of each leg, m (default 5)")
    parser.add_argument("--dy", default="12", help="step across of each leg, m (default 12: 13 m legs)")
    parser.add_argument("--x0", help="first traversal's centre (default S/2)")
    parser.add_argument("-o", "--output", required=True)
    a = parser.parse_args()
    spacing = Fraction(a.spacing)
    for name, value in (("--spacing", spacing), ("--reach", Fraction(a.reach)), ("--dy", Fraction(a.dy)),
                        ("--length", Fraction(a.length))):
        if value <= 0:
            parser.error("%s must be > 0" % name)
    if Fraction(a.dx) < 0:
        parser.error("--dx must be >= 0")
    legs = weaving_legs(Fraction(a.length), spacing, Fraction(a.reach), Fraction(a.dx), Fraction(a.dy),
                        Fraction(a.x0) if a.x0 else spacing / 2)
    plan = {"legs": [{"line": {"from": [str(p[0]), str(p[1])], "to": [str(q[0]), str(q[1])]}} for p, q in legs]}
    with open(a.output, "w") as out:
        json.dump(plan, out, indent=1)
    print(f"{len(legs)} legs written to {a.output}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""An outside agent for haptic-exploration: greedy frontier exploration (Yamauchi 1997) on the
map's variance. At each plan it walks, breadth first over the traversable cells from the arm,
to the unknown cell of highest variance discounted by the walk's length (0.95 per cell), and
measures every cell of the way.

`tabletop score CONFIG --agent "/usr/bin/python3 haptic-exploration.py" --method frontier`
starts it for each trial and speaks the protocol of docs/external-methods.md on its standard
input and output, one JSON object per line: it answers "hello" once (when score starts) and
every "plan"; "episode" and "end" need no answer. Pure Python, no randomness."""
import json
import sys
from collections import deque

DISCOUNT = 0.95  # per cell walked: a near unknown cell is worth more than a far one


def plan(request, cols, rows):
    arm, traversable = request["arm"], request["traversable"]
    unknown, variance = request["unknown"], request["variance"]
    came_from = {arm: None}
    queue = deque([(arm, 0)])
    best, best_value = None, 0.0
    while queue:
        cell, dist = queue.popleft()
        if cell != arm and unknown[cell]:
            value = variance[cell] * DISCOUNT ** dist
            if value > best_value:
                best, best_value = cell, value
        w, v = cell % cols, cell // cols
        for nw, nv in ((w + 1, v), (w - 1, v), (w, v + 1), (w, v - 1)):
            nxt = nv * cols + nw
            if 0 <= nw < cols and 0 <= nv < rows and traversable[nxt] and nxt not in came_from:
                came_from[nxt] = cell
                queue.append((nxt, dist + 1))
    if best is None:
        return {"path": [], "stop": "no_frontier"}
    path = []
    while best != arm:
        path.append(best)
        best = came_from[best]
    return {"path": path[::-1]}


def main():
    cols = rows = 0
    for line in sys.stdin:
        if not line.strip():
            continue
        message = json.loads(line)
        kind = message["type"]
        if kind == "hello":
            answer = {"protocol": "tabletop-agent-1", "ready": True}
        elif kind == "episode":
            cols, rows = message["cols"], message["rows"]
            continue
        elif kind == "plan":
            answer = plan(message, cols, rows)
        else:  # "end"
            continue
        sys.stdout.write(json.dumps(answer) + "\n")
        sys.stdout.flush()  # the trial waits for each answer line


if __name__ == "__main__":
    main()

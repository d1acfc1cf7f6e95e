"""The compiled functions of :mod:`pct_objects.compiled` (imported only when numba is installed).

Module-level functions so that numba caches their machine code on disk
(``cache=True``): a process after the first loads them in well under a second
instead of compiling them again.
"""

from __future__ import annotations

import numba
import numpy as np

jit = numba.njit(cache=True)
"""Compiled once per machine: numba caches the machine code beside this file."""

HEADER = 4
"""``state[:4]``: the number of objects, bytes per pixel, the most colours of a key, the most
rectangles (``regions`` and ``exclude``) of an object."""
FIELDS = 13
"""Numbers per object before its colours: region (4), pick, band, invert, max_size, min_area,
max_area (0: none; either, or pick ``largest``, makes the pick look at connected blobs), count,
and the numbers of ``regions`` and ``exclude`` rectangles (after the colours, 4 numbers each)."""


@jit
def selected(plane, r, c, ch, colours, n, invert):
    """Is pixel ``c`` of row ``r`` (bytes ``c*ch .. c*ch+ch-1``) selected by the key?"""
    base = c * ch
    for k in range(n):
        same = True
        for j in range(ch):
            if plane[r, base + j] != colours[k, j]:
                same = False
                break
        if same:
            return not invert
    return invert


@jit
def row_any(plane, r, c0, c1, ch, colours, n, invert):
    """Does row ``r`` hold a selected pixel in columns ``c0:c1``?"""
    if ch == 1 and n == 1:
        level = colours[0, 0]
        row = plane[r, c0:c1]
        acc = np.uint8(0)
        if invert:  # every value uint8: the loop is vectorised 16 or 32 pixels at a time
            for c in range(row.shape[0]):
                acc = np.uint8(acc | np.uint8(row[c] ^ level))
        else:
            for c in range(row.shape[0]):
                acc = np.uint8(acc | np.uint8(row[c] == level))
        return acc != 0
    for c in range(c0, c1):
        if selected(plane, r, c, ch, colours, n, invert):
            return True
    return False


@jit
def project(plane, r0, r1, c0, c1, ch, colours, n, invert, cols):
    """Mark in ``cols[:c1 - c0]`` the columns with a selected pixel in rows ``r0:r1``;
    return the first and the last row holding one (-1, -1: none)."""
    first = last = -1
    width = c1 - c0
    for c in range(width):
        cols[c] = 0
    fast = ch == 1 and n == 1
    level = colours[0, 0]
    for r in range(r0, r1):
        acc = np.uint8(0)
        row = plane[r, c0:c1]
        if fast and invert:
            for c in range(width):
                v = np.uint8(row[c] ^ level)
                cols[c] = np.uint8(cols[c] | v)
                acc = np.uint8(acc | v)
        elif fast:
            for c in range(width):
                v = np.uint8(row[c] == level)
                cols[c] = np.uint8(cols[c] | v)
                acc = np.uint8(acc | v)
        else:
            for c in range(width):
                if selected(plane, r, c0 + c, ch, colours, n, invert):
                    cols[c] = 1
                    acc = np.uint8(1)
        if acc:
            if first < 0:
                first = r
            last = r
    return first, last


@jit
def span(cols, width):
    """The first and last marked column of a projection (-1, -1: none)."""
    first = -1
    for c in range(width):
        if cols[c]:
            first = c
            break
    if first < 0:
        return -1, -1
    last = first
    for c in range(width - 1, first - 1, -1):
        if cols[c]:
            last = c
            break
    return first, last


@numba.njit(cache=True, inline="always")  # (locate's hot loop: inlined)
def pick_box(plane, top, bottom, left, right, pick, band, ch, key, count, invert, cols):
    """The picked box ``(x0, y0, x1, y1)`` of the selected pixels in a region of ``plane``
    (-1s: none): ``pick`` 0 (all, largest) the box around them all, 1-4 (lowest, highest,
    rightmost, leftmost) the box of the band of ``band`` rows (columns) at the picked edge."""
    r0, r1, c0, c1 = top, bottom, left, right
    if pick == 1 or pick == 2:  # lowest / highest: the edge row, then its band
        edge = -1
        if pick == 1:
            for r in range(bottom - 1, top - 1, -1):
                if row_any(plane, r, left, right, ch, key, count, invert):
                    edge = r
                    break
            r0, r1 = max(top, edge + 1 - band), edge + 1
        else:
            for r in range(top, bottom):
                if row_any(plane, r, left, right, ch, key, count, invert):
                    edge = r
                    break
            r0, r1 = edge, min(bottom, edge + band)
        if edge < 0:
            return -1, -1, -1, -1
    elif pick == 3 or pick == 4:  # rightmost / leftmost: the edge column, then its band
        first, _ = project(plane, top, bottom, left, right, ch, key, count, invert, cols)
        if first < 0:
            return -1, -1, -1, -1
        a, b = span(cols, right - left)
        if pick == 3:
            edge = left + b
            c0, c1 = max(left, edge + 1 - band), edge + 1
        else:
            edge = left + a
            c0, c1 = edge, min(right, edge + band)
    y0, y1 = project(plane, r0, r1, c0, c1, ch, key, count, invert, cols)
    if y0 < 0:
        return -1, -1, -1, -1
    a, b = span(cols, c1 - c0)
    return c0 + a, y0, c0 + b, y1


@jit
def selection(plane, top, bottom, left, right, ch, key, count, invert, state, rects, n_in,
              n_out):
    """The region's mask (``uint8`` 0/1, region coordinates) of the selected pixels inside the
    ``n_in`` rectangles at ``state[rects:]`` (none: the whole region) and outside the ``n_out``
    after them (``top, bottom, left, right``, clipped to the region)."""
    h, w = bottom - top, right - left
    mask = np.zeros((h, w), dtype=np.uint8)
    for k in range(max(n_in, 1)):
        r0, r1, c0, c1 = top, bottom, left, right
        if n_in > 0:
            b = rects + 4 * k
            r0, r1 = max(top, state[b]), min(bottom, state[b + 1])
            c0, c1 = max(left, state[b + 2]), min(right, state[b + 3])
        for r in range(r0, r1):
            for c in range(c0, c1):
                if selected(plane, r, c, ch, key, count, invert):
                    mask[r - top, c - left] = 1
    for k in range(n_out):
        b = rects + 4 * (n_in + k)
        for r in range(max(top, state[b]), min(bottom, state[b + 1])):
            for c in range(max(left, state[b + 2]), min(right, state[b + 3])):
                mask[r - top, c - left] = 0
    return mask


@jit
def blobs(mask, min_area, max_area, largest):
    """A region's ``mask`` (0/1) of the connected blobs (8-connected) of the selected pixels
    (``mask``, 0/1) of at least ``min_area`` and at most ``max_area`` pixels (0: no bound), and
    with ``largest`` only the largest of them (ties: the one whose first pixel, row by row,
    comes first): one labelling pass with a union-find, one pass resolving the labels."""
    h, w = mask.shape
    labels = np.zeros((h, w), dtype=np.int32)
    parent = np.empty(h * w + 1, dtype=np.int32)
    n = 0
    for r in range(h):
        for c in range(w):
            if not mask[r, c]:
                continue
            label = 0
            for dr, dc in ((-1, -1), (-1, 0), (-1, 1), (0, -1)):
                rr, cc = r + dr, c + dc
                if rr < 0 or cc < 0 or cc >= w or labels[rr, cc] == 0:
                    continue
                other = labels[rr, cc]
                while parent[other] != other:
                    other = parent[other]
                if label == 0:
                    label = other
                elif other != label:  # two blobs met: the later root joins the earlier
                    if other < label:
                        parent[label] = other
                        label = other
                    else:
                        parent[other] = label
            if label == 0:
                n += 1
                parent[n] = label = n
            labels[r, c] = label
    area = np.zeros(n + 1, dtype=np.int64)
    order = np.zeros(n + 1, dtype=np.int64)  # roots in the order of their first pixel
    seen = 0
    for r in range(h):
        for c in range(w):
            label = labels[r, c]
            if label == 0:
                continue
            root = label
            while parent[root] != root:
                root = parent[root]
            parent[label] = root
            labels[r, c] = root
            if area[root] == 0:
                order[seen] = root
                seen += 1
            area[root] += 1
    keep = np.zeros(n + 1, dtype=np.uint8)
    best = 0
    for k in range(seen):
        root = order[k]
        if (min_area > 0 and area[root] < min_area) or (max_area > 0 and area[root] > max_area):
            continue
        if not largest:
            keep[root] = 1
        elif best == 0 or area[root] > area[best]:
            best = root
    if largest and best > 0:
        keep[best] = 1
    out = np.zeros((h, w), dtype=np.uint8)
    for r in range(h):
        for c in range(w):
            out[r, c] = keep[labels[r, c]]
    return out


@jit
def locate(plane, state):
    """Each object's ``(x0, y0, x1, y1)`` (inclusive, pixels) into ``state`` (-1s: not seen).

    ``state`` is one ``int64`` array (one argument: each array argument costs about 0.1 us
    of the call): ``n, channels, most colours, most rectangles``, then per object ``FIELDS``
    (top, bottom, left, right, pick code, band, invert, max_size, min_area, max_area (0:
    none), colour count, regions and exclude counts), its colours (``most * channels``
    bytes), its rectangles (``4 * most rectangles``) and the four numbers of its box (written
    here).
    """
    n, ch, most = state[0], state[1], state[2]
    extra = most * ch + 4 * state[3]  # the colours and the rectangles
    stride = FIELDS + extra + 4
    cols = np.empty(plane.shape[1], dtype=np.uint8)
    key = np.empty((most, ch), dtype=np.uint8)
    zero = np.zeros((1, 1), dtype=np.uint8)  # the key "not 0" of a blobs mask
    for i in range(n):
        base = HEADER + i * stride
        top, bottom, left, right = state[base], state[base + 1], state[base + 2], state[base + 3]
        pick, band, invert = state[base + 4], state[base + 5], state[base + 6] != 0
        max_size, min_area, max_area = state[base + 7], state[base + 8], state[base + 9]
        count, n_in, n_out = state[base + 10], state[base + 11], state[base + 12]
        for k in range(most):
            for j in range(ch):
                key[k, j] = state[base + FIELDS + k * ch + j]
        box = base + FIELDS + extra
        state[box] = state[box + 1] = state[box + 2] = state[box + 3] = -1
        filtered = min_area > 0 or max_area > 0 or pick == 5
        if filtered or n_in + n_out > 0:  # connected blobs, rectangles: pick on a mask
            mask = selection(plane, top, bottom, left, right, ch, key, count, invert, state,
                             base + FIELDS + most * ch, n_in, n_out)
            if filtered:
                mask = blobs(mask, min_area, max_area, pick == 5)
            x0, y0, x1, y1 = pick_box(mask, 0, bottom - top, 0, right - left,
                                      0 if pick == 5 else pick, band, 1, zero, 1, True, cols)
            if x0 < 0:
                continue
            x0, y0, x1, y1 = x0 + left, y0 + top, x1 + left, y1 + top
        else:
            x0, y0, x1, y1 = pick_box(plane, top, bottom, left, right, pick, band, ch, key,
                                      count, invert, cols)
            if x0 < 0:
                continue
        if max_size > 0 and (x1 - x0 >= max_size or y1 - y0 >= max_size):
            continue
        state[box], state[box + 1], state[box + 2], state[box + 3] = x0, y0, x1, y1


MEM_HEADER = 14
"""``mem[:14]`` (float64) of :func:`track`: objects, history capacity, axis x?, player index
(-1: none), target index (-1: none), line (NaN: the player's edge), target before the player?, the walls
(2), the last crossing (seen?, position, line), where the signals start, and the frames per
step velocities are divided by (1: px per step)."""
PER_TRACK = 10
"""Numbers per object in ``mem`` before its history ring: max_jump, x, y, vx, vy, the ring's
count and start, ``split_wider`` and (with it) ``max_size`` (0: none, for both), where its
extent signals start (w, h, left, right, top, bottom; -1: none); then ``2 * capacity``
numbers (x, y of each remembered position)."""


@jit
def crossing(p, v, target, q, u, lo, hi):
    """``pct_perception.line_crossing(p, v, target, q, u, lo, hi)`` with the same floating-point
    operations in the same order: ``(met, position, steps)``; ``lo < hi`` checked by the caller."""
    d = target - p
    if d == 0:
        steps = 0.0
    elif v == 0 or (d > 0) != (v > 0):
        return False, 0.0, 0.0
    else:
        steps = d / v
    span = hi - lo
    free = q - lo + u * steps  # Python's order: (q - lo) + (u * steps)
    m = free % (2.0 * span)
    if m <= span:
        return True, lo + m, steps
    return True, lo + 2.0 * span - m, steps


@jit
def floats(state):
    """The float64 tail of ``state``: what follows the boxes' part (:func:`locate`'s)."""
    n, ch, most = state[0], state[1], state[2]
    extra = most * ch + 4 * state[3]  # the colours and the rectangles
    return state[HEADER + n * (FIELDS + extra + 4):].view(np.float64)


@jit
def track(state):
    """Every object's position, velocity and presence from the boxes in ``state`` (written by
    :func:`locate`), then the player's and the target's signals, into ``mem``: the numbers
    :class:`pct_objects.perception.Track` and ``ObjectsPerceiver.perceive`` compute, in
    their order (the same floats)."""
    n, ch, most = state[0], state[1], state[2]
    extra = most * ch + 4 * state[3]  # the colours and the rectangles
    stride = FIELDS + extra + 4
    mem = floats(state)
    cap = int(mem[1])
    axis_x = mem[2] != 0.0
    player, target = int(mem[3]), int(mem[4])
    out = int(mem[12])
    frames = mem[13]
    per = PER_TRACK + 2 * cap
    for i in range(n):
        box = HEADER + i * stride + FIELDS + extra
        t = MEM_HEADER + i * per
        ring = t + PER_TRACK
        s = out + 6 * i
        count, start = int(mem[t + 5]), int(mem[t + 6])
        if state[box] < 0:
            mem[t + 5] = 0.0
            mem[t + 3] = mem[t + 4] = 0.0
            mem[s], mem[s + 1], mem[s + 2], mem[s + 3] = mem[t + 1], mem[t + 2], 0.0, 0.0
            mem[s + 4], mem[s + 5] = 0.0, 1.0
            continue
        x = (state[box] + state[box + 2]) / 2.0
        y = (state[box + 1] + state[box + 3]) / 2.0
        if count:
            last = (start + count - 1) % cap
            if (abs(x - mem[ring + 2 * last]) > mem[t]
                    or abs(y - mem[ring + 2 * last + 1]) > mem[t]):
                count = start = 0
        if count < cap:
            k = (start + count) % cap
            count += 1
        else:
            k = start
            start = (start + 1) % cap
        mem[ring + 2 * k], mem[ring + 2 * k + 1] = x, y
        mem[t + 5], mem[t + 6] = count, start
        steps = count - 1
        if steps:
            vx = (x - mem[ring + 2 * start]) / steps
            vy = (y - mem[ring + 2 * start + 1]) / steps
            if frames != 1.0:
                vx, vy = vx / frames, vy / frames
        else:
            vx = vy = 0.0
        mem[t + 1], mem[t + 2], mem[t + 3], mem[t + 4] = x, y, vx, vy
        mem[s], mem[s + 1], mem[s + 2], mem[s + 3] = x, y, vx, vy
        mem[s + 4], mem[s + 5] = 1.0, 0.0
        if mem[t + 9] >= 0:  # extent: true (while not seen the last values stay)
            e = out + int(mem[t + 9])
            x0, y0, x1, y1 = state[box], state[box + 1], state[box + 2], state[box + 3]
            mem[e], mem[e + 1] = float(x1 - x0 + 1), float(y1 - y0 + 1)
            mem[e + 2], mem[e + 3], mem[e + 4], mem[e + 5] = x0, x1, y0, y1
    if player < 0:  # no player (and so no target)
        return
    s = out + 6 * n
    p = MEM_HEADER + player * per
    pos = mem[p + 1] if axis_x else mem[p + 2]
    mem[s] = pos
    mem[s + 1] = mem[p + 3] if axis_x else mem[p + 4]
    if target < 0:
        return
    q = MEM_HEADER + target * per
    if state[HEADER + target * stride + FIELDS + extra] >= 0:
        line = mem[5]
        if line != line:  # NaN: the player's edge facing the target (its centre while unseen)
            pbox = HEADER + player * stride + FIELDS + extra
            before = mem[6] != 0.0
            if state[pbox] < 0:
                line = mem[p + 2] if axis_x else mem[p + 1]
            elif axis_x:
                line = float(state[pbox + 1] if before else state[pbox + 3])
            else:
                line = float(state[pbox] if before else state[pbox + 2])
        if axis_x:
            met, where, when = crossing(mem[q + 2], mem[q + 4], line, mem[q + 1], mem[q + 3],
                                        mem[7], mem[8])
            now = mem[q + 1]
        else:
            met, where, when = crossing(mem[q + 1], mem[q + 3], line, mem[q + 2], mem[q + 4],
                                        mem[7], mem[8])
            now = mem[q + 2]
        if met and np.isfinite(where):
            mem[s + 2], mem[s + 3] = where, when
            mem[9], mem[10], mem[11] = 1.0, where, line
        else:
            mem[s + 2], mem[s + 3] = now, 0.0
            mem[9] = 0.0
        mem[s + 4] = 1.0
    else:
        if mem[s + 2] != mem[s + 2]:  # NaN: no value since the reset
            mem[s + 2] = pos
        mem[s + 3], mem[s + 4] = 0.0, 0.0
        mem[9] = 0.0
    mem[s + 5] = pos - mem[s + 2]


@jit
def locate_and_track(plane, state):
    """:func:`locate` then :func:`track`: a frame's signals in one call; ``False`` (and no
    tracking) if a picked object with ``split_wider`` is that wide: its parts are found in
    Python, then :func:`track` is called. An object with ``split_wider`` that needs no split
    gets its ``max_size`` here (:func:`locate` leaves it to the split)."""
    locate(plane, state)
    n, ch, most = state[0], state[1], state[2]
    extra = most * ch + 4 * state[3]  # the colours and the rectangles
    stride = FIELDS + extra + 4
    mem = floats(state)
    per = PER_TRACK + 2 * int(mem[1])
    axis_x = mem[2] != 0.0
    for i in range(n):
        split = mem[MEM_HEADER + i * per + 7]
        box = HEADER + i * stride + FIELDS + extra
        if split > 0 and state[HEADER + i * stride + 4] != 0 and state[box] >= 0:
            wide = state[box + 2] - state[box] if axis_x else state[box + 3] - state[box + 1]
            if wide >= split:
                return False
    for i in range(n):
        t = MEM_HEADER + i * per
        box = HEADER + i * stride + FIELDS + extra
        size = mem[t + 8]
        if mem[t + 7] > 0 and size > 0 and state[box] >= 0 and (
                state[box + 2] - state[box] >= size or state[box + 3] - state[box + 1] >= size):
            state[box] = state[box + 1] = state[box + 2] = state[box + 3] = -1
    track(state)
    return True

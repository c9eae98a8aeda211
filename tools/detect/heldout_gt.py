#!/usr/bin/env python3
"""Ground truth for the frames surround-train-hog holds out for validation, by interpolation.

    tools/detect/heldout_gt.py GT FRAMES [--gap G] [--every K] [--min-height PX] > OUT

GT and FRAMES are a hand-made MOTChallenge-17 ground truth and its annotated-frame list (e.g.
udacity-clips/gt/shadow/gt.txt and frames.txt). Writes, for the trainer's held-out mining frames
(the frames from 1 to the last annotated one that are >= G frames from every annotated frame, the
k-th of them held out when k % K == 1 % K: tools/train_hog, defaults G 3, K 5), the boxes
interpolated as boxes_at() does (core/detect/src/training_samples.cpp: linear for an id in both
neighbouring annotated frames, as is when in one; flag 1 when flag 1 in either). Interpolated boxes
less than --min-height [px] tall (default 40) are written as don't care (flag 0): small, fast
oncoming vehicles are where the interpolation is least trustworthy. An estimate, for choosing
options on frames that are not the annotated ones; never a test set.
"""
import sys


def main(argv):
    args, gap, every, min_h, pos = list(argv), 3, 5, 40.0, []
    while args:
        a = args.pop(0)
        if a in ('--gap', '--every', '--min-height'):
            if not args:
                sys.exit(f'heldout_gt: {a} needs a value')
            try:
                v = float(args.pop(0))
            except ValueError:
                sys.exit(f'heldout_gt: {a} needs a number')
            if a == '--gap':
                gap = int(v)
            elif a == '--every':
                every = int(v)
            else:
                min_h = v
        else:
            pos.append(a)
    if len(pos) != 2 or gap < 1 or every < 2:
        sys.exit(__doc__)
    ann = {}
    try:
        for line in open(pos[0]):
            v = line.strip().split(',')
            if len(v) >= 7:
                ann.setdefault(int(float(v[0])), []).append((int(float(v[1])), [float(x) for x in v[2:6]], int(float(v[6]))))
        listed = sorted(int(x) for x in open(pos[1]).read().split())
    except (OSError, ValueError) as e:
        sys.exit(f'heldout_gt: cannot read {pos[0]} / {pos[1]}: {e}')
    for f in listed:
        ann.setdefault(f, [])
    keys = sorted(ann)
    k = 0
    for f in range(1, keys[-1] + 1):
        if any(abs(a - f) < gap for a in keys):
            continue
        held = k % every == 1 % every
        k += 1
        if not held:
            continue
        prev = max(a for a in keys if a < f)
        nxt = min(a for a in keys if a > f)
        s = (f - prev) / (nxt - prev)
        out, seen = [], set()
        for i, b, fl in ann[prev]:
            q = [x for x in ann[nxt] if x[0] == i and i >= 0]
            if q:
                seen.add(i)
                b = [b[j] + s * (q[0][1][j] - b[j]) for j in range(4)]
                fl = 1 if fl or q[0][2] else 0
            out.append((i, b, fl))
        out += [x for x in ann[nxt] if x[0] < 0 or x[0] not in seen]
        for i, b, fl in out:
            if b[3] < min_h:
                fl = 0
            print(f'{f},{i},{b[0]:.1f},{b[1]:.1f},{b[2]:.1f},{b[3]:.1f},{fl},3,1')


if __name__ == '__main__':
    main(sys.argv[1:])

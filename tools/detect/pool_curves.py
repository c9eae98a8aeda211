#!/usr/bin/env python3
"""Pools the score-threshold curves of several surround-detect runs (one per clip) into one.

    tools/detect/pool_curves.py /tmp/shadow.csv:16:36 /tmp/small1.csv:9:12 [--at P]

Each argument is CSV:FRAMES:VEHICLES, a --curve-out file with the number of annotated frames and
must-find vehicles of its run (surround-detect prints both). At every score threshold used by any
clip, TP and FP are the sums of the clips' counts at that threshold (a clip's counts at threshold t
are those of its smallest listed threshold >= t, since its curve lists every detection score).
Prints the best TPR at <= 0.3, 0.5, 1 and 2 FP/frame over all clips, with the threshold and the
per-clip counts there; --at P prints the counts at p >= P too.
"""
import bisect
import sys


def load(path):
    rows = []
    with open(path) as f:
        header = f.readline().strip().split(',')
        if header[:1] != ['score_threshold'] or 'tp' not in header or 'fp' not in header:
            sys.exit(f"pool_curves: '{path}' is not a surround-detect --curve-out file")
        i_tp, i_fp = header.index('tp'), header.index('fp')
        for line in f:
            v = line.strip().split(',')
            if len(v) == len(header):
                rows.append((float(v[0]), int(v[i_tp]), int(v[i_fp])))
    rows.sort()
    return rows


def counts_at(rows, t):
    i = bisect.bisect_left([r[0] for r in rows], t - 1e-12)
    return (rows[i][1], rows[i][2]) if i < len(rows) else (0, 0)


def main(argv):
    at = None
    clips = []
    args = list(argv)
    while args:
        a = args.pop(0)
        if a == '--at':
            if not args:
                sys.exit('pool_curves: --at needs a score')
            at = float(args.pop(0))
            continue
        parts = a.rsplit(':', 2)
        if len(parts) != 3:
            sys.exit(f"pool_curves: '{a}' must be CSV:FRAMES:VEHICLES")
        clips.append((parts[0], load(parts[0]), int(parts[1]), int(parts[2])))
    if not clips:
        sys.exit(__doc__)
    frames = sum(c[2] for c in clips)
    vehicles = sum(c[3] for c in clips)
    thresholds = sorted({r[0] for c in clips for r in c[1]})

    def pooled(t):
        per = [counts_at(c[1], t) for c in clips]
        return sum(p[0] for p in per), sum(p[1] for p in per), per

    def show(t, label):
        tp, fp, per = pooled(t)
        print(f"{label} p >= {t:.6g}: TP {tp}/{vehicles} FP {fp} TPR {tp / vehicles:.3f} FP/frame {fp / frames:.3f}")
        for c, (ctp, cfp) in zip(clips, per):
            print(f"    {c[0]}: TP {ctp}/{c[3]} FP {cfp} TPR {ctp / c[3]:.3f} FP/frame {cfp / c[2]:.3f}")

    points = [(t,) + pooled(t)[:2] for t in thresholds]
    for limit in (0.3, 0.5, 1.0, 2.0):
        ok = [p for p in points if p[2] <= limit * frames + 1e-9]
        if not ok:
            print(f"<= {limit} FP/frame: no threshold")
            continue
        best = max(ok, key=lambda p: (p[1], -p[2]))
        show(best[0], f"best TPR at <= {limit} FP/frame:")
    if at is not None:
        show(at, 'at')


if __name__ == '__main__':
    main(sys.argv[1:])

#!/usr/bin/env python3
"""Score-threshold curve of a surround-detect --mot-out file inside an image region.

    tools/detect/region_curve.py GT DETECTIONS [--x-min PX] [--x-max PX] [--frames LIST] [--curve-out CSV]

GT is MOTChallenge-17 ground truth ('frame,id,left,top,width,height,flag,...', flag 0 = don't
care); DETECTIONS is 'frame,-1,left,top,width,height,score,...'. Only boxes (truth and detections)
whose centre x lies in [--x-min, --x-max) [px] count (default: no limit), for labels that cover one part of
the image only (e.g. the oncoming carriageway). Frames: --frames (a comma-separated list or a file
with one number a line), else every frame with a GT line. Matching as count_frame()
(core/detect/detection_metrics.cpp, Eq. 2.2): best score first, a detection is a TP when IoU > 0.5
with a not yet matched flag-1 box (the best such IoU), ignored when IoU > 0.5 with a flag-0 box, else
a FP. Prints the best TPR at <= 0.3, 0.5, 1 and 2 FP/frame; --curve-out writes 'score_threshold,tp,fp'
rows (one per detection score), which tools/detect/pool_curves.py reads.
"""
import os
import sys


def read_boxes(path, what):
    rows = []
    try:
        with open(path) as f:
            for n, line in enumerate(f, 1):
                line = line.strip()
                if not line:
                    continue
                v = line.split(',')
                try:
                    rows.append((int(float(v[0])), float(v[2]), float(v[3]), float(v[4]), float(v[5]), float(v[6])))
                except (ValueError, IndexError):
                    sys.exit(f"region_curve: {what} '{path}' line {n}: expected 'frame,id,left,top,width,height,flag|score,...'")
    except OSError as e:
        sys.exit(f"region_curve: cannot read {what} '{path}': {e.strerror}")
    return rows


def iou(a, b):
    ix = max(0.0, min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0]))
    iy = max(0.0, min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1]))
    inter = ix * iy
    return inter / (a[2] * a[3] + b[2] * b[3] - inter) if inter > 0 else 0.0


def parse_frames(v):
    text = open(v).read() if os.path.isfile(v) else v.replace(',', '\n')
    try:
        return sorted({int(x) for x in text.split()})
    except ValueError:
        sys.exit(f"region_curve: --frames '{v}' must be a file of frame numbers or a comma-separated list")


def main(argv):
    args = list(argv)
    x_min, x_max, frames, curve_out, pos = float('-inf'), float('inf'), None, None, []
    while args:
        a = args.pop(0)
        if a in ('--x-min', '--x-max', '--frames', '--curve-out'):
            if not args:
                sys.exit(f'region_curve: {a} needs a value')
            v = args.pop(0)
            if a in ('--x-min', '--x-max'):
                try:
                    x = float(v)
                except ValueError:
                    sys.exit(f"region_curve: {a} '{v}' must be a number of pixels")
                if a == '--x-min':
                    x_min = x
                else:
                    x_max = x
            elif a == '--frames':
                frames = parse_frames(v)
            else:
                curve_out = v
        elif a.startswith('--'):
            sys.exit(f"region_curve: unknown flag '{a}'")
        else:
            pos.append(a)
    if len(pos) != 2:
        sys.exit(__doc__)
    inside = lambda r: x_min <= r[1] + 0.5 * r[3] < x_max
    gt = [r for r in read_boxes(pos[0], 'ground truth') if inside(r)]
    det = [r for r in read_boxes(pos[1], 'detections') if inside(r)]
    if frames is None:
        frames = sorted({r[0] for r in read_boxes(pos[0], 'ground truth')})
    fs = set(frames)
    vehicles = sum(1 for r in gt if r[0] in fs and r[5] != 0)
    # One pass per frame in score order; every detection gets its outcome at its own score.
    events = []  # (score, tp, fp)
    for f in frames:
        truth = [r for r in gt if r[0] == f]
        matched = [False] * len(truth)
        for d in sorted((r for r in det if r[0] == f), key=lambda r: -r[5]):
            best, best_iou, dont_care = -1, 0.5, False
            for i, t in enumerate(truth):
                v = iou(d[1:5], t[1:5])
                if v <= 0.5:
                    continue
                if t[5] == 0:
                    dont_care = True
                elif not matched[i] and v > best_iou:
                    best, best_iou = i, v
            if best >= 0:
                matched[best] = True
                events.append((d[5], 1, 0))
            elif not dont_care:
                events.append((d[5], 0, 1))
    events.sort(key=lambda e: -e[0])
    curve, tp, fp = [], 0, 0
    for i, (s, dtp, dfp) in enumerate(events):
        tp, fp = tp + dtp, fp + dfp
        if i + 1 == len(events) or events[i + 1][0] < s:
            curve.append((s, tp, fp))
    print(f"{len(frames)} frames, {vehicles} must-find vehicles with centre x in [{x_min:g}, {x_max:g})")
    for limit in (0.3, 0.5, 1.0, 2.0):
        ok = [c for c in curve if c[2] <= limit * len(frames) + 1e-9]
        if not ok:
            print(f"<= {limit} FP/frame: no threshold")
            continue
        s, t, f = max(ok, key=lambda c: (c[1], -c[2]))
        print(f"best TPR at <= {limit} FP/frame: p >= {s:.6g}: TP {t}/{vehicles} FP {f} "
              f"TPR {t / max(1, vehicles):.3f} FP/frame {f / len(frames):.3f}")
    if curve_out:
        with open(curve_out, 'w') as out:
            out.write('score_threshold,tp,fp\n')
            for s, t, f in reversed(curve):
                out.write(f'{s:.9g},{t},{f}\n')


if __name__ == '__main__':
    main(sys.argv[1:])

#!/usr/bin/env python3
"""Per-vehicle scores of a surround-detect run: for every must-find (flag 1) ground-truth box of
the annotated frames, the best score among the detections that frame it at IoU > 0.5 (Eq. 2.2),
or the best IoU of any detection when none does. Lists the vehicles a threshold misses.

    tools/detect/vehicle_scores.py GT.txt FRAMES.txt DETECTIONS.txt [--below P] [--name CLIP]

GT.txt is MOTChallenge-17 ground truth (frame,id,left,top,width,height,flag,...), FRAMES.txt one
annotated frame a line, DETECTIONS.txt a surround-detect --mot-out file (frame,id,left,top,width,
height,score,...; run it with a low --score-threshold, e.g. 0.01). Prints one line per vehicle,
"clip frame id WxH score" (score '-' and the best IoU when no detection frames it); with --below P
only the vehicles whose best score is < P (the misses at p >= P, before one-to-one matching).
"""
import sys


def boxes(path, want_flag=None):
    out = {}
    with open(path) as f:
        for n, line in enumerate(f, 1):
            v = line.strip().split(',')
            if len(v) < 7:
                if line.strip():
                    sys.exit(f"vehicle_scores: '{path}' line {n}: needs at least 7 comma-separated fields")
                continue
            frame, ident = int(float(v[0])), int(float(v[1]))
            box = tuple(float(x) for x in v[2:6])
            last = float(v[6])
            if want_flag is not None and int(last) != want_flag:
                continue
            out.setdefault(frame, []).append((ident, box, last))
    return out


def iou(a, b):
    ax2, ay2, bx2, by2 = a[0] + a[2], a[1] + a[3], b[0] + b[2], b[1] + b[3]
    w = min(ax2, bx2) - max(a[0], b[0])
    h = min(ay2, by2) - max(a[1], b[1])
    if w <= 0 or h <= 0:
        return 0.0
    inter = w * h
    return inter / (a[2] * a[3] + b[2] * b[3] - inter)


def main(argv):
    args, below, name = [], None, ''
    i = 0
    while i < len(argv):
        if argv[i] == '--below' and i + 1 < len(argv):
            below = float(argv[i + 1])
            i += 2
        elif argv[i] == '--name' and i + 1 < len(argv):
            name = argv[i + 1]
            i += 2
        else:
            args.append(argv[i])
            i += 1
    if len(args) != 3:
        sys.exit(__doc__)
    gt = boxes(args[0], want_flag=1)
    with open(args[1]) as f:
        frames = [int(x) for x in f.read().split()]
    det = boxes(args[2])
    for frame in frames:
        for ident, g, _ in gt.get(frame, []):
            best, best_iou = None, 0.0
            for _, d, score in det.get(frame, []):
                o = iou(g, d)
                best_iou = max(best_iou, o)
                if o > 0.5 and (best is None or score > best):
                    best = score
            if below is not None and best is not None and best >= below:
                continue
            shown = f"{best:.3f}" if best is not None else f"- (best IoU {best_iou:.2f})"
            print(f"{name} {frame} {ident} {g[2]:.0f}x{g[3]:.0f} {shown}".strip())


if __name__ == '__main__':
    main(sys.argv[1:])

#!/usr/bin/env python3
# Markdown tables of surround-al results.json files: Table 4.2-4.7 columns, TPR and FP/frame at p >= 0.5,
# FP/frame at equal TPR 0.5 / 0.6 / 0.7 and the passive / misclassification ratio, and where the
# training samples of each query method came from (training_sources).
#
#   al_tables.py results.json                 # one run
#   al_tables.py a/results.json b/results.json ...  # each run, then the pooled ratios over the runs
#
# Pooled over runs (e.g. seeds 1, 2, 3) per size and TPR level: the mean passive FP/frame over the
# mean misclassification FP/frame (ratio of means: the FP counts of all runs together, every run
# evaluated on the same 25 frames), and the geometric mean of the per-run ratios. A run where a
# method never reaches the TPR level is left out of that level.
import json, sys, math

names = {'passive': 'Random samples (passive)', 'confidence-labelled': 'Labelled query by confidence',
         'confidence-unlabelled': 'Unlabelled query by confidence', 'misclassification': 'Query by misclassification'}
LEVELS = (0.5, 0.6, 0.7)


def fp_at(curve, t):
    c = [p['fp_per_frame'] for p in curve if p['tpr'] + 1e-12 >= t]
    return min(c) if c else float('nan')


def at_half(curve):
    pts = [p for p in curve if p['score_threshold'] >= 0.5]
    return min(pts, key=lambda p: p['score_threshold']) if pts else {'tpr': 0, 'fp_per_frame': 0, 'fdr': 0}


def h(s): return f"{s/3600:.2f} h"


def f2(v): return '-' if math.isnan(v) else f"{v:.2f}"


def label(r):
    o = []
    if 'seed' in r: o.append(f"seed {r['seed']}")
    if 'clip_frames' in r: o.append('clip frames ' + ('on' if r['clip_frames'] else 'off'))
    if r.get('review_score'): o.append(f"review p >= {r['review_score']}")
    if r.get('surplus') and r['surplus'] != 'first': o.append(f"surplus {r['surplus']}")
    return ', '.join(o)


def tables(r):
    rows = r['rows']
    for fam in sorted(set(x['family'] for x in rows)):
        for size in sorted(set(x['samples'] for x in rows)):
            sel = [x for x in rows if x['family'] == fam and x['samples'] == size]
            if not sel: continue
            print(f"\n**{fam}, {size} samples**\n")
            print("| Method | Data samples (pos/neg) | Total data | Labelling time | Total time | Indep. samples? | TPR (p >= 0.5) | FP/frame (p >= 0.5) | FP/frame at TPR 0.5 | at TPR 0.6 | at TPR 0.7 |")
            print("|---|---|---|---|---|---|---|---|---|---|---|")
            for x in sel:
                m = x['method']; c = x['eval']['curve']; hh = at_half(c)
                lab = x['corpus_labelling_time_s'] if m == 'passive' else x['query_labelling_time_s']
                tot = x['corpus_labelling_time_s'] + x['query_labelling_time_s']
                print(f"| {names[m]} | {x['samples']} ({x['positives']}/{x['negatives']}) | {x['total_data']} | {h(lab)}{' [projected]' if m=='passive' else ''} | {h(tot)} | {'Yes' if m in ('confidence-unlabelled','misclassification') else 'No'} | {hh['tpr']:.3f} | {hh['fp_per_frame']:.2f} | {f2(fp_at(c,.5))} | {f2(fp_at(c,.6))} | {f2(fp_at(c,.7))} |")
            d = {x['method']: x for x in sel}
            if 'passive' in d and 'misclassification' in d:
                out = []
                for t in LEVELS:
                    a = fp_at(d['passive']['eval']['curve'], t); b = fp_at(d['misclassification']['eval']['curve'], t)
                    if math.isnan(a) or math.isnan(b): continue
                    out.append(f"TPR {t}: {a:.2f} / {b:.2f} = " + (f"{a/b:.2f}x" if b > 0 else "inf"))
                if out: print("\nPassive / query by misclassification FP/frame at equal TPR: " + "; ".join(out) + ".")
            src = [x for x in sel if x.get('training_sources') and x['method'] != 'passive']
            for x in src:
                parts = []
                for s, dec in sorted(x['training_sources'].items()):
                    parts.append(f"{s} " + ", ".join(f"{k} {v}" for k, v in sorted(dec.items())))
                print(f"\nTraining samples of {names[x['method']].lower()} by source: " + "; ".join(parts) + ".")


def pooled(runs):
    print("\n**Pooled over the runs** (" + "; ".join(label(r) or '?' for r in runs) + ")\n")
    print("| family | samples | TPR | passive FP/frame per run | misclassification FP/frame per run | ratio per run | mean passive / mean misclassification | geometric mean of the ratios |")
    print("|---|---|---|---|---|---|---|---|")
    keys = sorted({(x['family'], x['samples']) for r in runs for x in r['rows']})
    for fam, size in keys:
        for t in LEVELS:
            ps, qs, rs = [], [], []
            for r in runs:
                d = {x['method']: x for x in r['rows'] if x['family'] == fam and x['samples'] == size}
                if 'passive' not in d or 'misclassification' not in d: continue
                a = fp_at(d['passive']['eval']['curve'], t); b = fp_at(d['misclassification']['eval']['curve'], t)
                if math.isnan(a) or math.isnan(b): continue
                ps.append(a); qs.append(b); rs.append(a / b if b > 0 else float('inf'))
            if not ps: continue
            mp, mq = sum(ps) / len(ps), sum(qs) / len(qs)
            fin = [x for x in rs if math.isfinite(x) and x > 0]
            gm = math.exp(sum(math.log(x) for x in fin) / len(fin)) if fin and len(fin) == len(rs) else float('nan')
            print(f"| {fam} | {size} | {t} | {' / '.join(f'{v:.2f}' for v in ps)} | {' / '.join(f'{v:.2f}' for v in qs)} | "
                  f"{' / '.join(f'{v:.2f}x' for v in rs)} | {mp:.3f} / {mq:.3f} = {mp/mq:.2f}x | {f2(gm)}{'x' if not math.isnan(gm) else ''} |")


if __name__ == '__main__':
    if len(sys.argv) < 2:
        sys.exit("usage: al_tables.py results.json [results.json ...]")
    runs = [json.load(open(p)) for p in sys.argv[1:]]
    for p, r in zip(sys.argv[1:], runs):
        if len(runs) > 1: print(f"\n### {p} ({label(r)})")
        tables(r)
    if len(runs) > 1: pooled(runs)

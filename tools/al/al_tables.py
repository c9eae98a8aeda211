#!/usr/bin/env python3
# Markdown tables of a surround-al results.json: Table 4.2-4.7 columns, TPR and FP/frame at p >= 0.5,
# FP/frame at equal TPR 0.5 / 0.6 / 0.7 and the passive / misclassification ratio. Usage: al_tables.py results.json
import json,sys,math
r=json.load(open(sys.argv[1]))
names={'passive':'Random samples (passive)','confidence-labelled':'Labelled query by confidence','confidence-unlabelled':'Unlabelled query by confidence','misclassification':'Query by misclassification'}
def fp_at(curve,t):
    c=[p['fp_per_frame'] for p in curve if p['tpr']+1e-12>=t]
    return min(c) if c else float('nan')
def at_half(curve):
    pts=[p for p in curve if p['score_threshold']>=0.5]
    return min(pts,key=lambda p:p['score_threshold']) if pts else {'tpr':0,'fp_per_frame':0,'fdr':0}
def h(s): return f"{s/3600:.2f} h"
rows=r['rows']
for fam in sorted(set(x['family'] for x in rows)):
  for size in sorted(set(x['samples'] for x in rows)):
    sel=[x for x in rows if x['family']==fam and x['samples']==size]
    if not sel: continue
    print(f"\n**{fam}, {size} samples**\n")
    print("| Method | Data samples (pos/neg) | Total data | Labelling time | Total time | Indep. samples? | TPR (p >= 0.5) | FP/frame (p >= 0.5) | FP/frame at TPR 0.5 | at TPR 0.6 | at TPR 0.7 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for x in sel:
        m=x['method']; c=x['eval']['curve']; hh=at_half(c)
        lab = x['corpus_labelling_time_s'] if m=='passive' else x['query_labelling_time_s']
        tot = x['corpus_labelling_time_s']+x['query_labelling_time_s']
        f=lambda v: '-' if math.isnan(v) else f"{v:.2f}"
        print(f"| {names[m]} | {x['samples']} ({x['positives']}/{x['negatives']}) | {x['total_data']} | {h(lab)}{' [projected]' if m=='passive' else ''} | {h(tot)} | {'Yes' if m in ('confidence-unlabelled','misclassification') else 'No'} | {hh['tpr']:.3f} | {hh['fp_per_frame']:.2f} | {f(fp_at(c,.5))} | {f(fp_at(c,.6))} | {f(fp_at(c,.7))} |")
    d={x['method']:x for x in sel}
    if 'passive' in d and 'misclassification' in d:
        out=[]
        for t in (0.5,0.6,0.7):
            a=fp_at(d['passive']['eval']['curve'],t); b=fp_at(d['misclassification']['eval']['curve'],t)
            if math.isnan(a) or math.isnan(b): continue
            out.append(f"TPR {t}: {a:.2f} / {b:.2f} = " + (f"{a/b:.2f}x" if b > 0 else "inf"))
        if out: print("\nPassive / query by misclassification FP/frame at equal TPR: " + "; ".join(out) + ".")

"""Semantic comparison of model descriptions and printer.ssd: python3 compare_descriptions.py BEFORE_DIR AFTER_DIR.

Every variable of BEFORE must be in AFTER with the same value reference, causality, variability,
initial, type, start (as a number for Reals), unit, range and description; the outputs must have the
same dependencies (by name). Exit code 1 on a difference.
"""
import sys, xml.etree.ElementTree as ET
from pathlib import Path

def local(tag): return tag.split('}')[-1]

def md(path):
    root = ET.parse(path).getroot()
    vars_ = []
    for sv in root.find('ModelVariables'):
        t = list(sv)[0]
        a = dict(sv.attrib); ta = dict(t.attrib)
        start = ta.get('start')
        if start is not None and local(t.tag) == 'Real': start = float(start)
        vars_.append(dict(name=a['name'], vr=int(a['valueReference']), causality=a.get('causality'),
            variability=a.get('variability'), initial=a.get('initial'), type=local(t.tag), start=start,
            unit=ta.get('unit'), min=ta.get('min') and float(ta['min']), max=ta.get('max') and float(ta['max']),
            description=a.get('description')))
    names = [v['name'] for v in vars_]
    ms = root.find('ModelStructure')
    outs = {}
    for u in ms.find('Outputs') if ms.find('Outputs') is not None else []:
        d = u.get('dependencies')
        outs[names[int(u.get('index'))-1]] = None if d is None else sorted(names[int(i)-1] for i in d.split())
    init = [names[int(u.get('index'))-1] for u in (ms.find('InitialUnknowns') or [])]
    units = {u.get('name'): dict(list(u)[0].attrib) for u in (root.find('UnitDefinitions') or [])}
    top = {k: v for k, v in root.attrib.items() if k != 'guid'}
    cs = dict(root.find('CoSimulation').attrib)
    de = {k: float(v) for k, v in root.find('DefaultExperiment').attrib.items()}
    cats = [dict(c.attrib) for c in root.find('LogCategories')]
    return dict(vars=vars_, outputs=outs, init=init, units=units, top=top, cs=cs, de=de, cats=cats)

def ssd(path):
    root = ET.parse(path).getroot()
    comps = []
    for c in root.iter():
        if local(c.tag) == 'Component':
            conns = [(k.get('name'), k.get('kind'), local(list(k)[0].tag)) for k in c.iter() if local(k.tag) == 'Connector']
            comps.append((c.get('name'), c.get('source'), c.get('type'), conns))
    links = [tuple(c.get(a) for a in ('startElement','startConnector','endElement','endConnector')) for c in root.iter() if local(c.tag) == 'Connection']
    de = [ {k: float(v) for k, v in e.attrib.items()} for e in root.iter() if local(e.tag) == 'DefaultExperiment']
    step = [e.get('baseStepSize') for e in root.iter() if local(e.tag) == 'FixedStepAlgorithm']
    ann = [e.get('type') for e in root.iter() if local(e.tag) == 'Annotation']
    return dict(root=(local(root.tag), root.get('version'), root.get('name')), comps=comps, links=links, de=de, step=step, ann=ann)

before, after = Path(sys.argv[1]), Path(sys.argv[2])
status = 0
for f in sorted(before.glob('*.xml')):
    a, b = md(f), md(after / f.name)
    diffs = []
    extra_b = [v for v in b['vars'] if v['name'] not in {x['name'] for x in a['vars']}]
    missing = [v['name'] for v in a['vars'] if v['name'] not in {x['name'] for x in b['vars']}]
    bb = {v['name']: v for v in b['vars']}
    for v in a['vars']:
        if v['name'] not in bb: continue
        w = bb[v['name']]
        for k in v:
            if v[k] != w[k]: diffs.append(f"  {v['name']}.{k}: {v[k]!r} -> {w[k]!r}")
    for k in ('outputs', 'units', 'top', 'cs', 'de', 'cats'):
        if a[k] != b[k]: diffs.append(f"  {k}: {a[k]!r} -> {b[k]!r}")
    if [n for n in a['init']] != [n for n in b['init'] if n in {x['name'] for x in a['vars']}]:
        diffs.append(f"  initial unknowns differ")
    print(f"{f.name}: {len(a['vars'])} variables before, {len(b['vars'])} after; "
          f"missing {missing}; added {[v['name'] for v in extra_b]}; "
          f"{len(diffs)} differences in the variables present before")
    for d in diffs: print(d)
    for v in extra_b: print(f"  added: {v}")
    if diffs or missing: status = 1
a, b = ssd(before / 'printer.ssd'), ssd(after / 'printer.ssd')
for k in a:
    same = a[k] == b[k]
    print(f"printer.ssd {k}: {'same' if same else 'DIFFERENT'}")
    if not same: status = 1; print('  ', a[k], '\n  ', b[k])
sys.exit(status)

#!/usr/bin/env python3
"""Medians of the Google Benchmark repetitions (bench/run.sh) into results/bench/<cpu-model>.json and .md."""
import argparse, json, os, re, statistics, subprocess

def cpu_model():
    info = open('/proc/cpuinfo').read()
    field = lambda k: re.search(r'^%s\s*:\s*(.*)$' % k, info, re.M).group(1).strip()
    return '%s (family %s, model %s)' % (field('model name'), field('cpu family'), field('model'))

def slug(s):
    return re.sub(r'[^a-z0-9]+', '-', s.lower()).strip('-')

def medians(files):
    runs = {}
    for f in files:
        for b in json.load(open(f))['benchmarks']:
            if b.get('run_type') != 'iteration' or 'error_occurred' in b:
                continue
            r = runs.setdefault(b['run_name'], {'real': [], 'cpu': [], 'counters': {}, 'label': b.get('label', '')})
            r['real'].append(b['real_time'] * {'ns': 1e-9, 'us': 1e-6, 'ms': 1e-3, 's': 1.0}[b['time_unit']])
            r['cpu'].append(b['cpu_time'] * {'ns': 1e-9, 'us': 1e-6, 'ms': 1e-3, 's': 1.0}[b['time_unit']])
            for k, v in b.items():
                if k not in ('name', 'run_name', 'run_type', 'repetitions', 'repetition_index', 'threads', 'iterations',
                             'real_time', 'cpu_time', 'time_unit', 'family_index', 'per_family_instance_index', 'label',
                             'aggregate_name', 'aggregate_unit') and isinstance(v, (int, float)):
                    r['counters'].setdefault(k, []).append(v)
    return {name: {'seconds_real': statistics.median(r['real']), 'seconds_cpu': statistics.median(r['cpu']),
                   'repetitions': len(r['real']), 'label': r['label'],
                   **{k: statistics.median(v) for k, v in r['counters'].items()}} for name, r in runs.items()}

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--out'); ap.add_argument('--commit'); ap.add_argument('--command')
    ap.add_argument('--load', nargs=2); ap.add_argument('files', nargs='+')
    a = ap.parse_args()
    m = medians(a.files)
    model = cpu_model()
    step = lambda g, simd, th, sort=1, skin=1200: m.get('BM_DragStep/grains:%d/simd:%d/threads:%d/sort:%d/skin_um:%d/min_time:2.000/real_time' % (g, simd, th, sort, skin))
    rate = lambda r, key='seconds_real': r and r.get('particle_steps_per_s') and (r['particle_steps_per_s'] if key == 'seconds_real' else r['particle_steps_per_s'] * r['seconds_real'] / r['seconds_cpu'])
    summary = {}
    for g in (31276, 46900):
        ref, one, two = step(g, 0, 1), step(g, 1, 1), step(g, 1, 2)
        if one:
            summary['%d grains, SIMD, 1 thread [M particle-steps/s]' % g] = rate(one) / 1e6
            summary['%d grains, SIMD, 1 thread, from CPU time [M particle-steps/s]' % g] = rate(one, 'cpu') / 1e6
            summary['%d grains, rebuilds per step' % g] = one['rebuilds_per_step']
            summary['%d grains, bytes per grain' % g] = one['bytes_per_grain']
        if ref and one:
            summary['%d grains, reference, 1 thread [M particle-steps/s]' % g] = rate(ref) / 1e6
            summary['%d grains, SIMD / reference' % g] = rate(one) / rate(ref)
        if one and two:
            summary['%d grains, 2 threads / 1 thread, separate runs' % g] = rate(two) / rate(one)
        ratio = m.get('BM_TwoThreadsOverOne/grains:%d/min_time:4.000' % g)
        if ratio:
            summary['%d grains, 2 threads / 1 thread, turn by turn' % g] = ratio['ratio']
    for g, th, fl in ((31276, 1, 0), (31276, 2, 0), (31276, 1, 1), (46900, 1, 0)):
        r = m.get('BM_NextKickInKernel/grains:%d/threads:%d/float:%d/min_time:4.000' % (g, th, fl))
        if r:
            summary['%d grains, %d thread(s)%s, step(true) / step(), turn by turn' % (g, th, ', float' if fl else '')] = r['ratio']
    r = m.get('BM_TwoReplicasOverOne/min_time:4.000')
    if r:
        summary['1 replica alone [M particle-steps/s]'] = r['one_particle_steps_per_s'] / 1e6
        summary['2 replicas on 2 cores [M particle-steps/s]'] = r['two_particle_steps_per_s'] / 1e6
        summary['2 replicas on 2 cores / 1 replica, turn by turn'] = r['ratio']
    result = {'cpu_model': model, 'commit': a.commit, 'command': a.command, 'load_average_before': a.load[0],
              'load_average_after': a.load[1], 'summary': summary, 'benchmarks': m}
    os.makedirs(a.out, exist_ok=True)
    base = os.path.join(a.out, slug(model))
    json.dump(result, open(base + '.json', 'w'), indent=1, sort_keys=True)
    with open(base + '.md', 'w') as f:
        f.write('# Benchmarks on %s\n\nCommit `%s`, `%s`; medians of %s repetitions; load average %s before, %s after.\n\n'
                % (model, a.commit, a.command, max(r['repetitions'] for r in m.values()), a.load[0], a.load[1]))
        f.write('| summary | value |\n|---|---|\n')
        for k, v in summary.items():
            f.write('| %s | %.3g |\n' % (k, v))
        f.write('\n| benchmark | wall time | CPU time | counters |\n|---|---|---|---|\n')
        for name, r in m.items():
            counters = ', '.join('%s %.4g' % (k, v) for k, v in r.items() if k not in ('seconds_real', 'seconds_cpu', 'repetitions', 'label'))
            f.write('| %s %s | %.4g us | %.4g us | %s |\n' % (name.replace('/min_time:2.000', '').replace('/min_time:4.000', ''), r['label'],
                                                         r['seconds_real'] * 1e6, r['seconds_cpu'] * 1e6, counters))
    print(open(base + '.md').read())

if __name__ == '__main__':
    main()

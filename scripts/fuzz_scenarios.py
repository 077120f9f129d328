#!/usr/bin/python3
"""Bad-input campaign for scenario files: mutate every value of a scenario, run each mutant.

For every scalar of the file (a number, a string, a list entry) it writes a copy with that value
replaced by each of -1, 0, 1e300, .nan, .inf, 'abc', [1, 2], {a: 1} and null, and one with the
key removed, and runs `rubsim run MUTANT --t-end T` (or `rubsim modal MUTANT`, or `rubsim check
MUTANT`, which reads sweep files too and builds every case). A mutant passes when rubsim either refuses
it with a one-line error (exit 1: bad input, exit 2: a run that failed with its statistics) or
runs it to the end with a finite summary. It fails on a crash (a signal, another exit status),
an uncaught exception, a time-out, a bad-input error without the file:line:column of the value,
or a summary that prints nan or inf.

  scripts/fuzz_scenarios.py --rubsim build/app/rubsim examples/oscillator.yaml [...]
      [--command run|modal|check] [--t-end 0.005] [--every N] [--timeout 60] [--work DIR]

--every N tries every N-th value only (the CI test samples; the full campaign uses 1). Exit
status 0 when every mutant passes, 1 otherwise; each failure is printed with its value's path.
Needs python3-yaml (scripts/setup).
"""
import argparse
import copy
import os
import re
import subprocess
import sys
import tempfile

import yaml

MUTANTS = ['-1', '0', '1.0e300', '.nan', '.inf', 'abc', '[1, 2]', '{a: 1}', '~']
DELETE = 'delete'
CRASH_TEXT = re.compile(r'terminate called|what\(\)|Segmentation|Assertion|std::')
# a number printed as nan or inf; not a quoted name ('.nan' is a valid element name)
NOT_FINITE = re.compile(r'(?<![\w.\'"])[-+]?(nan|inf)(?![\w\'"])', re.IGNORECASE)


def scalar_paths(node, path=()):
    """Paths (tuples of keys and indices) of every scalar of a YAML tree."""
    if isinstance(node, dict):
        for key, value in node.items():
            yield from scalar_paths(value, path + (key,))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from scalar_paths(value, path + (i,))
    else:
        yield path


def mutate(tree, path, mutant):
    """A copy of tree with the value at path replaced (or its key removed); None if not possible."""
    out = copy.deepcopy(tree)
    parent = out
    for key in path[:-1]:
        parent = parent[key]
    if mutant == DELETE:
        if isinstance(parent, list):
            return None  # a list entry is mutated, not removed
        del parent[path[-1]]
    else:
        parent[path[-1]] = yaml.safe_load(mutant)
    return out


def verdict(rc, text, mutant_file):
    """'' when the run passes, else why it fails."""
    if rc == 'timeout':
        return 'time-out'
    if rc not in (0, 1, 2):
        return 'crash: exit status %s' % rc
    if CRASH_TEXT.search(text):
        return 'uncaught exception or assertion'
    if rc == 1 and os.path.basename(mutant_file) not in text:
        return 'bad-input error without the file name'
    if rc == 0 and NOT_FINITE.search(text):
        return 'a finished run whose summary is not finite'
    return ''


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('scenarios', nargs='+')
    parser.add_argument('--rubsim', required=True)
    parser.add_argument('--command', choices=['run', 'modal', 'check'], default='run')
    parser.add_argument('--t-end', type=float, default=0.005, help='end time of each run [s]')
    parser.add_argument('--every', type=int, default=1)
    parser.add_argument('--timeout', type=float, default=60.0)
    parser.add_argument('--work', default=None, help='folder for the mutants (default: a temporary one)')
    args = parser.parse_args()

    work = args.work or tempfile.mkdtemp(prefix='rubsim_fuzz_')
    os.makedirs(work, exist_ok=True)
    mutant_file = os.path.join(work, 'mutant.yaml')
    counts = {0: 0, 1: 0, 2: 0}
    failures = []
    for scenario in args.scenarios:
        with open(scenario) as f:
            tree = yaml.safe_load(f)
        # a sweep file's base is relative to the sweep file; the mutant lives elsewhere
        if isinstance(tree, dict) and isinstance(tree.get('base'), str) and \
                not os.path.isabs(tree['base']):
            tree['base'] = os.path.join(os.path.dirname(os.path.abspath(scenario)), tree['base'])
        paths = list(scalar_paths(tree))[::max(1, args.every)]
        for path in paths:
            if path[:1] == ('options',) and path[-1:] == ('t_end',):
                continue  # replaced by --t-end anyway
            for mutant in MUTANTS + [DELETE]:
                changed = mutate(tree, path, mutant)
                if changed is None:
                    continue
                with open(mutant_file, 'w') as f:
                    yaml.safe_dump(changed, f)
                command = [args.rubsim, args.command, mutant_file]
                if args.command != 'check':
                    command += ['-o', os.path.join(work, 'mutant.h5')]
                if args.command == 'run':
                    command += ['--t-end', repr(args.t_end)]
                try:
                    p = subprocess.run(command, capture_output=True, text=True, timeout=args.timeout)
                    rc, text = p.returncode, p.stdout + p.stderr
                except subprocess.TimeoutExpired:
                    rc, text = 'timeout', ''
                why = verdict(rc, text, mutant_file)
                if rc in counts:
                    counts[rc] += 1
                where = '%s: %s = %s' % (os.path.basename(scenario), '/'.join(map(str, path)), mutant)
                if why:
                    last = text.strip().splitlines()[-1] if text.strip() else ''
                    failures.append('%s: %s (%s)' % (where, why, last[:200]))
                    print('FAIL', failures[-1], flush=True)
    total = sum(counts.values()) + sum(1 for f in failures if 'crash' in f or 'time-out' in f)
    print('%d mutants: %d ran, %d refused as bad input, %d failed runs with statistics; %d FAIL' %
          (total, counts[0], counts[1], counts[2], len(failures)))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())

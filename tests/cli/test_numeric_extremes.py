#!/usr/bin/env python3
"""Every numeric option of every computing command at the extremes of a double.

The options are read from each command's --help, so that one added later is tried too. Each run
must end within 20 s with exit 0 (a result), 1 (a computation that failed, saying why) or 2 (the
input refused, saying what is allowed); nothing printed may hold nan or inf, and nothing may be an
internal error. Usage: KYVADLO=path python3 test_numeric_extremes.py
"""
import concurrent.futures
import os
import re
import subprocess
import sys
import tempfile

k = os.environ['KYVADLO']
out = tempfile.mkdtemp()
values = ['1e308', '-1e308', '1e-320', '-1e-300', '0', '-1', '9223372036854775808', '1e6']
# Options that take no number, or whose own test is elsewhere (files, names, choices).
not_numbers = {'-o', '--output', '--format', '--method', '--model', '--lang', '--style', '--data-root', '--shard'}
# Durations: a million seconds is a real request that takes minutes, refused only by --max-steps.
durations = {'--t-end', '--t-max'}
# What each command needs beside the option tried, kept small.
# The double pendulum's runs are short, and its large finite values smaller: at 1e6 rad/s (or
# with g = 9e18, 3e9 rad/s) the absolute tolerance meets the rounding of such speeds and 10 ms
# of motion are minutes of honest, interruptible work, which --max-steps bounds.
fast_double = {'1e6': '1e4', '9223372036854775808': '1e12'}
context = [
    ('period', []),
    ('simulate', ['--t-end', '1', '--samples', '3']),
    ('simulate', ['--model', 'double', '--t-end', '0.01', '--samples', '3']),
    ('simulate', ['--model', 'damped', '--c', '0.5', '--t-end', '1', '--samples', '3']),
    ('spectrum', ['--t-end', '10']),
    ('spectrum', ['--model', 'double', '--t-end', '1']),
    ('stability', []),
    ('stability', ['--model', 'double']),
    ('lyapunov', ['--t-end', '0.01', '--renormalise', '0.005']),
    ('flipmap', ['--size', '8', '--t-max', '1', '-o', os.path.join(out, 'map.csv')]),
]
number_word = re.compile(r'(?<![A-Za-z])[-+]?(nan|inf|infinity)(?![A-Za-z])', re.I)
# Under the sanitizers (the suite built with KYVADLO_SANITIZE) each process starts slowly, so every
# second case runs there, alternating between options so that each value is still tried; the
# plain build runs them all.
stride = 2 if os.environ.get('KYVADLO_TEST_SANITIZED') else 1
fails = 0
cases = []
for cmd, extra in context:
    helptext = subprocess.run([k, cmd, '--help'], capture_output=True, text=True).stdout
    options = []
    for line in helptext.splitlines():
        m = re.match(r'\s+(?:-\w,)?(--[\w-]+)\s+(\S+)', line)
        if m and m.group(1) not in not_numbers and not m.group(2).startswith('-'):
            options.append(m.group(1))
    if not options:
        print(f'FAIL: {cmd}: no numeric options found in its --help')
        fails += 1
    for n, opt in enumerate(options):
        for i, v in enumerate(values):
            if opt in durations and v == '1e6':
                continue
            if (i + n) % stride:
                continue
            if cmd == 'lyapunov' or 'double' in extra:
                v = fast_double.get(v, v)
            args = [k, cmd] + [a for j, a in enumerate(extra) if not (extra[j - (j % 2)] == opt)] + [opt, v]
            # Each run its own output file, as the runs go in parallel.
            cases.append([os.path.join(out, f'{len(cases)}-{os.path.basename(a)}') if a.startswith(out) else a for a in args])


def verdict(args):
    """What is wrong with one run, or None."""
    try:
        r = subprocess.run(args, capture_output=True, text=True, timeout=20)
    except subprocess.TimeoutExpired:
        return f'{" ".join(args[1:])}: still running after 20 s'
    text = r.stdout + r.stderr
    why = []
    if r.returncode not in (0, 1, 2):
        why.append(f'exit {r.returncode}')
    if r.returncode == 1 and 'kyvadlo: failed:' not in r.stderr:
        why.append('exit 1 without a message')
    if r.returncode == 2 and 'kyvadlo: error:' not in r.stderr:
        why.append('exit 2 without a message')
    if number_word.search(text):
        why.append('prints nan or inf')
    if 'internal error' in text:
        why.append('internal error')
    if not why:
        return None
    last = text.strip().splitlines()[-1][:200] if text.strip() else ''
    return f'{" ".join(args[1:])}: {", ".join(why)}: {last}'


# The runs are independent processes, most of them a refusal that waits on start-up more than it
# computes: a few at a time keep the cores busy.
with concurrent.futures.ThreadPoolExecutor(max_workers=2 * (os.cpu_count() or 1)) as pool:
    for problem in pool.map(verdict, cases):
        if problem:
            fails += 1
            print(f'FAIL: {problem}')
print(f'numeric extremes: {len(cases) - fails} passed, {fails} failed')
sys.exit(1 if fails else 0)

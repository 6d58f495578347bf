#!/usr/bin/env python3
"""Whole scenes assembled and mutated from the example scenes, for scripts/fuzz-nightly.sh.

    python3 scripts/scene_mutator.py SEED COUNT OUTDIR SCENE.toml...

Writes COUNT scenes OUTDIR/m-SEED-I.toml. Each starts from one of the given scenes and takes
panels, tables and values from the others, then mutates a few values: numbers to a double's
extremes or a neighbour, strings to long, empty or control-laden ones, a key dropped or moved
into another table, a value of another type. The same SEED gives the same scenes.
"""
import json
import os
import random
import sys
import tomllib

seed, count, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
rng = random.Random(seed)
scenes = []
for path in sys.argv[4:]:
    try:
        with open(path, 'rb') as f:
            scenes.append(tomllib.load(f))
    except (OSError, tomllib.TOMLDecodeError):
        pass
if not scenes:
    sys.exit('scene_mutator: no readable scene')

numbers = [0, -0.0, 1, -1, 0.5, 1e-320, 5e-324, 1e308, -1e308, 1.7976931348623157e308, 2**53, 2**63 - 1, -2**63,
           3.14159, 1e6, 1e-9, 1e12, 240, 241, 10**7, 10**9]
strings = ['', ' ', '0', '-1', 'nan', 'inf', '1e308', '1e-320s', '90deg', '1e9deg', '-5cm', '1 s', '1km', 'pi', '-pi',
           '<b>', '<i>unclosed', '&amp;', '&#0;', '\x1b[31mred\x1b[0m', '\x07', 'x' * 3000, 'line\n' * 60, '..', '../../etc/passwd',
           '/dev/zero', 'ž' * 50, '\u202e', 'top-right', 'log', 'linear', 'double', 'simple', 'damped', 'png', 'mp4']


def any_value(depth=0):
    r = rng.random()
    if r < 0.4:
        return rng.choice(numbers)
    if r < 0.75:
        return rng.choice(strings)
    if r < 0.85:
        return rng.choice([True, False])
    if r < 0.95 and depth < 2:
        return [any_value(depth + 1) for _ in range(rng.choice([0, 1, 2, 4, 300]))]
    return {'cs': rng.choice(strings), 'en': rng.choice(strings)}


def leaves(node, path=()):
    """(container, key) of every value that is not a table or an array of tables."""
    if isinstance(node, dict):
        for k, v in node.items():
            if isinstance(v, (dict, list)) and not (isinstance(v, list) and v and not isinstance(v[0], dict)):
                yield from leaves(v, path + (k,))
            yield node, k
    elif isinstance(node, list):
        for i, v in enumerate(node):
            if isinstance(v, (dict, list)):
                yield from leaves(v, path + (i,))
            else:
                yield node, i


def tables(node):
    if isinstance(node, dict):
        yield node
        for v in node.values():
            yield from tables(v)
    elif isinstance(node, list):
        for v in node:
            yield from tables(v)


def copy(v):
    """A deep copy: what is taken from a donor or moved never makes the tree a cycle."""
    return json.loads(json.dumps(v))


def mutate(scene):
    donors = [copy(s) for s in rng.sample(scenes, min(3, len(scenes)))]
    # Assemble: panels and top-level tables from other scenes.
    for d in donors:
        # Panels from a scene of the same sort (a figure's or an animation's): a moving panel
        # in a figure is refused at once, and says nothing more.
        same_sort = ('video' in d) == ('video' in scene)
        if same_sort and rng.random() < 0.5 and isinstance(d.get('panel'), list) and d['panel']:
            scene.setdefault('panel', []).append(copy(rng.choice(d['panel'])))
        for key in ('model', 'video', 'style', 'scene'):
            if key in d and rng.random() < 0.2:
                scene[key] = copy(d[key])
    # A video made small and short first (a mutation may still change that): a render is then
    # seconds, and the run's --max-frames does not refuse every teaching scene.
    if isinstance(scene.get('video'), dict):
        scene['video']['size'] = [96, 64]
        if 'segment' not in scene['video']:  # segments are placed in the scene's own duration
            scene['video']['duration'] = '2s'
            scene['video'].pop('title_card', None)
            scene['video'].pop('subtitle', None)
    # Few mutations: most of a scene stays valid, so the render gets past the parse.
    for _ in range(rng.choice([0, 1, 1, 2, 3])):
        spots = list(leaves(scene))
        if not spots:
            break
        box, key = rng.choice(spots)
        r = rng.random()
        if r < 0.45:
            old = box[key]
            if isinstance(old, (int, float)) and not isinstance(old, bool) and rng.random() < 0.5:
                box[key] = rng.choice([old * 10, old / 10, -old, old + 1, old * 1e100])
            else:
                box[key] = any_value()
        elif r < 0.6 and isinstance(box, dict):
            del box[key]
        elif r < 0.75:
            others = [t for t in tables(scene) if t is not box]
            if others and isinstance(box, dict):
                rng.choice(others)[key] = copy(box.pop(key))
        else:
            donor_spots = list(leaves(rng.choice(donors)))
            if donor_spots:
                b, k = rng.choice(donor_spots)
                box[key] = copy(b[k])
    return scene


def toml_key(k):
    k = str(k)
    return k if k and all(c.isalnum() or c in '-_' for c in k) else json.dumps(k)


def toml_value(v):
    if isinstance(v, bool):
        return 'true' if v else 'false'
    if isinstance(v, int):
        return str(v) if -2**63 <= v < 2**63 else repr(float(v))
    if isinstance(v, float):
        return 'nan' if v != v else ('inf' if v == float('inf') else ('-inf' if v == float('-inf') else repr(v)))
    if isinstance(v, str):
        return json.dumps(v)  # JSON's escapes are TOML's basic string's
    if isinstance(v, list):
        return '[' + ', '.join(toml_value(x) for x in v) + ']'
    if isinstance(v, dict):
        return '{ ' + ', '.join(f'{toml_key(k)} = {toml_value(x)}' for k, x in v.items()) + ' }'
    raise TypeError(type(v))


def toml_text(d, prefix=''):
    lines, subs = [], []
    for k, v in d.items():
        if isinstance(v, dict) and v and all(isinstance(x, (dict, list)) for x in v.values()) and rng.random() < 0.8:
            subs.append(('table', k, v))
        elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
            subs.append(('array', k, v))
        elif isinstance(v, dict) and rng.random() < 0.7:
            subs.append(('table', k, v))
        else:
            lines.append(f'{toml_key(k)} = {toml_value(v)}')
    text = '\n'.join(lines) + ('\n' if lines else '')
    for kind, k, v in subs:
        name = f'{prefix}{toml_key(k)}'
        if kind == 'table':
            text += f'\n[{name}]\n' + toml_text(v, name + '.')
        else:
            for t in v:
                text += f'\n[[{name}]]\n' + toml_text(t, name + '.')
    return text


os.makedirs(out, exist_ok=True)
for i in range(count):
    scene = mutate(copy(rng.choice(scenes)))
    try:
        text = toml_text(scene)
    except (TypeError, ValueError):
        continue
    with open(os.path.join(out, f'm-{seed}-{i}.toml'), 'w', encoding='utf-8', errors='surrogatepass') as f:
        f.write(text)

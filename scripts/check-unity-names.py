#!/usr/bin/env python3
"""The unity build (CMakeLists.txt, LINELOC_UNITY_BUILD) compiles up to 8 sources of a target as one
translation unit, where every file's anonymous namespace is the same namespace. Two files' local helpers of
one name then become one overload set, and a local helper hides a public function of its name for every
later file of the batch: a call silently goes to the wrong function (a real case: calibrate_command's local
read_image answered disparity's calls, with another error message). This check fails when a name declared
at namespace scope inside an anonymous namespace is also declared that way in another file of the same
layer, or is a public name of a layer the file can see. It reads clang-formatted code line by line, which
is what this repository holds; a top-level declaration it cannot parse is not checked.
Usage: scripts/check-unity-names.py [ROOT]"""
import collections
import os
import re
import subprocess
import sys

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), '..')
files = subprocess.check_output(['git', '-C', root, 'ls-files', '*.cpp', '*.hpp']).decode().split()

LITERAL = re.compile(r'"(?:[^"\\]|\\.)*"|\'(?:[^\'\\]|\\.)*\'')
DECL = re.compile(r'^(?:template\s*<[^>]*>\s*)?(?:(?:static|inline|constexpr|const|\[\[nodiscard\]\])\s+)*'
                  r'[\w:<>,\s\*&]+?[\s\*&](\w+)\s*(?:\(|=|\{|;|\[)')
TYPE = re.compile(r'^(?:struct|class|enum class|enum|union)\s+(\w+)')
ALIAS = re.compile(r'^using\s+(\w+)\s*=')
NOT_DECL = ('return', 'namespace', 'using', 'typedef', 'extern', '}', 'TEST', 'BENCHMARK', 'INSTANTIATE')


def declarations(text):
    """(name, in_anonymous_namespace) for each declaration at namespace scope."""
    out, stack, in_block_comment = [], [], False
    for raw in text.split('\n'):
        line = LITERAL.sub('""', raw)
        if in_block_comment:
            if '*/' not in line:
                continue
            line, in_block_comment = line.split('*/', 1)[1], False
        line = re.sub(r'/\*.*?\*/', '', line).split('//')[0]
        if '/*' in line:
            line, in_block_comment = line.split('/*')[0], True
        at_namespace_scope = all(kind != 'block' for kind in stack)
        if at_namespace_scope and line and not line[0].isspace() and not line.startswith('#'):
            anonymous = 'anon' in stack
            m = TYPE.match(line) or ALIAS.match(line)
            if m:
                out.append((m.group(1), anonymous))
            elif not line.startswith(NOT_DECL):
                m = DECL.match(line)
                if m and m.group(1) not in ('operator', 'main'):
                    out.append((m.group(1), anonymous))
        for m in re.finditer(r'namespace\s*([\w:]*)\s*\{|\{|\}', line):
            token = m.group(0)
            if token.startswith('namespace'):
                stack.append('anon' if m.group(1) == '' else 'named')
            elif token == '{':
                stack.append('block')
            elif stack:
                stack.pop()
    return out


def layer(path):
    parts = path.split('/')
    if parts[0] == 'drivers' and len(parts) > 1 and parts[1] == 'sim':
        return 'drivers/sim'
    return parts[0]


# Which layers' public names a file of each layer can see (the layer rule, scripts/check-layers.sh).
SEES = {
    'core': {'core'},
    'sim': {'core', 'sim'},
    'drivers': {'core', 'drivers'},
    'drivers/sim': {'core', 'sim', 'drivers', 'drivers/sim'},
    'daemon': {'core', 'sim', 'drivers', 'drivers/sim', 'daemon'},
    'tools': {'core', 'sim', 'drivers', 'drivers/sim', 'tools'},
}
EVERYTHING = {'core', 'sim', 'drivers', 'drivers/sim', 'daemon', 'tools', 'tests', 'bench'}
SEES['bench'] = EVERYTHING - {'tests'}

local = collections.defaultdict(lambda: collections.defaultdict(set))  # layer -> name -> files
public = collections.defaultdict(lambda: collections.defaultdict(set))  # layer -> name -> files
for f in files:
    with open(os.path.join(root, f), errors='replace') as fh:
        for name, anonymous in declarations(fh.read()):
            (local if anonymous else public)[layer(f)][name].add(f)

problems = []
for lay, names in sorted(local.items()):
    for name, where in sorted(names.items()):
        if len(where) > 1:
            problems.append(f'{name}: file-local in {", ".join(sorted(where))}')
        for seen in sorted(SEES.get(lay, EVERYTHING)):
            others = public[seen].get(name, set()) - where
            if others:
                problems.append(f'{name}: file-local in {", ".join(sorted(where))}, public in {", ".join(sorted(others))}')
if problems:
    print('unity names: these file-local names can be confused in a unity batch; give them unique names or '
          'share one definition:')
    for p in problems:
        print('  ' + p)
    sys.exit(1)
print('unity names: ok')

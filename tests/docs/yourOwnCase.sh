#!/usr/bin/env bash
# Runs every command of docs/your-own-case.md, in order, as a user would paste them: the
# page's indented blocks, joined into one script, with the project's etc/bashrc for its first
# line and the cases under <workdir> instead of /tmp. Fails at the first command that fails
# (set -e, pipefail: a grep that finds nothing fails too). `paraview <case>.foam` opens a
# window; here it is replaced by ParaView's reader in pvpython (skipped without pvpython),
# which must find the fluid's T and the cloud's particles.
#   yourOwnCase.sh <workdir>
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
project="$(cd "$here/../.." && pwd)"
work="$1"
rm -rf "$work"; mkdir -p "$work"
script="$work/commands.sh"
python3 - "$project/docs/your-own-case.md" "$script" "$project" "$work" <<'PY'
import re, sys
page, out, project, work = sys.argv[1:]
lines = open(page).read().split('\n')
blocks, cur, prev_blank = [], None, True
for line in lines:
    if line.startswith('    ') and (cur is not None or prev_blank):
        cur = cur if cur is not None else []
        cur.append(line[4:])
    elif cur is not None and line.strip() == '':
        cur.append('')
    else:
        if cur is not None:
            blocks.append(cur)
        cur = None
    prev_blank = line.strip() == ''
if cur is not None:
    blocks.append(cur)
text = '\n'.join('\n'.join(b).rstrip() for b in blocks) + '\n'
# the page's /tmp first, so that a project that itself lives under /tmp keeps its path
text = text.replace('/tmp/', work + '/')
text = text.replace('source /path/to/thermalDEMFoam/etc/bashrc', 'source %s/etc/bashrc' % project)
text = re.sub(r'^paraview (\S+)$',
              r'if command -v pvpython > /dev/null; then pvpython "$PARAVIEW_CHECK" \1; '
              r'else echo "no pvpython: the .foam file not opened"; fi', text, flags=re.M)
open(out, 'w').write('set -euo pipefail\n' + text)
print('yourOwnCase.sh: %d blocks, %d lines of commands' % (len(blocks), text.count('\n')))
PY
export PARAVIEW_CHECK="$here/paraviewReads.py"
cd "$work"
bash -x "$script" > "$work/log.commands" 2>&1 || { tail -40 "$work/log.commands"; exit 1; }
grep -E '^(thermalDEM: (wall patch|filled|steps|[0-9]+ particles)|Mesh OK|paraviewReads)' \
    "$work/log.commands" || true
echo "yourOwnCase.sh: every command of docs/your-own-case.md ran"

#!/usr/bin/env bash
# The bed statistics are a function object (type thermalDEMBed): the heatingBed case for
# 0.02 s (20 steps of 1 ms) four ways.
#   every    writeInterval 1: a row per step (20 rows)
#   sparse   writeInterval 4, timeStart 0.01: rows at 0.012, 0.016, 0.02 only; their cumulative
#            columns (E_in, E_fluid, E_particles, residual) equal the every-step run's at the
#            same times (the balance is kept at every step, whatever is written), and Q_conv
#            is the mean of the every-step rows since the row before (1e-9 relative)
#   none     no functions entry: the solver runs, no bed.dat, the progress line still shows
#            the energy residual
#   post     thermalDEMFoam -postProcess on the every-step case leaves no new bed.dat
#   run.sh <workdir>
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
work=$1
source "$here/../../../etc/bashrc"
rm -rf "$work"; mkdir -p "$work"
prep() {  # prep <dir> <functions entry or "">
    cp -r "$here/../heatingBed" "$1"
    local cd="$1/system/controlDict"
    sed -i 's/^endTime .*/endTime         0.02;/; s/^writeInterval   0.1;/writeInterval   0.02;/' "$cd"
    python3 - "$cd" "$2" <<'PY'
import re, sys
path, entry = sys.argv[1], sys.argv[2]
s = open(path).read()
i = s.index('\nfunctions')
s = s[:i + 1] + (('functions\n{\n' + entry + '\n}\n') if entry else '')
open(path, 'w').write(s)
PY
    (cd "$1" && blockMesh > log.blockMesh 2>&1 && thermalDEMFoam > log.thermalDEMFoam 2>&1) \
        || { tail -20 "$1"/log.*; exit 1; }
}
prep "$work/every" 'thermalDEM { type thermalDEMBed; writeControl timeStep; writeInterval 1; }'
prep "$work/sparse" 'thermalDEM { type thermalDEMBed; writeControl timeStep; writeInterval 4; timeStart 0.01; }'
prep "$work/none" ''
ls "$work/every/postProcessing/thermalDEM/0/" > "$work/post.before"
(cd "$work/every" && thermalDEMFoam -postProcess -latestTime > log.postProcess 2>&1) \
    || { tail -20 "$work/every/log.postProcess"; exit 1; }
python3 - "$work" <<'PY'
import os, sys
import foamio
work = sys.argv[1]
ok = True
def fail(msg):
    global ok
    print('FAIL: ' + msg); ok = False
every, sparse = foamio.read_bed(os.path.join(work, 'every')), foamio.read_bed(os.path.join(work, 'sparse'))
print('every: %d rows, t = %g .. %g; sparse: %d rows at %s'
      % (len(every['time']), every['time'][0], every['time'][-1], len(sparse['time']),
         ' '.join('%g' % t for t in sparse['time'])))
if len(every['time']) != 20: fail('every: %d rows, expected 20' % len(every['time']))
want = [0.012, 0.016, 0.02]
if len(sparse['time']) != 3 or any(abs(a - b) > 1e-12 for a, b in zip(sparse['time'], want)):
    fail('sparse: rows at %s, expected %s' % (sparse['time'], want))
row = {round(t, 9): k for k, t in enumerate(every['time'])}
worst = 0.0
for k, t in enumerate(sparse['time']):
    j = row.get(round(t, 9))
    if j is None:
        fail('sparse row at %g has no every-step row' % t); continue
    for col in ('E_in', 'E_fluid', 'E_particles', 'residual'):
        if sparse[col][k] != every[col][j]:
            fail('%s at t = %g: %r (sparse) vs %r (every step)' % (col, t, sparse[col][k], every[col][j]))
    if k > 0:
        mean = sum(every['Q_conv'][j - 3:j + 1]) / 4
        dev = abs(sparse['Q_conv'][k] - mean) / abs(mean)
        worst = max(worst, dev)
print('cumulative columns identical at the sparse rows; Q_conv vs the mean of the 4 steps: %.3g relative' % worst)
if not worst <= 1e-9: fail('Q_conv is not the mean over the rows since the last one')
if os.path.exists(os.path.join(work, 'none', 'postProcessing', 'thermalDEM')):
    fail('none: postProcessing/thermalDEM was written without the function object')
log = open(os.path.join(work, 'none', 'log.thermalDEMFoam')).read()
if 'energy residual' not in log or '\nEnd' not in log:
    fail('none: the run did not end, or its progress line has no energy residual')
before = open(os.path.join(work, 'post.before')).read().split()
after = sorted(os.listdir(os.path.join(work, 'every', 'postProcessing', 'thermalDEM', '0')))
pp = os.path.join(work, 'every', 'postProcessing', 'thermalDEM')
extra = [d for d in os.listdir(pp) if d != '0']
if after != sorted(before) or extra:
    fail('-postProcess wrote bed files: %s %s' % (after, extra))
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
PY

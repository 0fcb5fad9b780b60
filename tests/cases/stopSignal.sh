#!/usr/bin/env bash
# A stop signal writes the state and stops: the heatingBed case, set to run 10 s, gets SIGTERM
# (a batch system's time limit) or SIGINT (Ctrl-C) once it has passed 0.005 s. Checks: the run
# exits 0 with the stop message, the last time it reached is written (fields, the cloud and its
# marker), and a continuation restarts from it with every particle (and warns that, from 12
# digits, it is not bit for bit).
#   stopSignal.sh <TERM|INT> <workdir>
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
sig=$1; work=$2
source "$here/../../etc/bashrc"
rm -rf "$work"; cp -r "$here/heatingBed" "$work"; cd "$work"
sed -i 's/^endTime .*/endTime         10;/' system/controlDict
blockMesh > log.blockMesh 2>&1
thermalDEMFoam > log.thermalDEMFoam 2>&1 &
pid=$!
for i in $(seq 1 600); do
    grep -q '^Time = 0.005$' log.thermalDEMFoam && break
    kill -0 $pid 2>/dev/null || break
    sleep 0.1
done
kill -$sig $pid
status=0
wait $pid || status=$?
[ $status = 0 ] || { tail -20 log.thermalDEMFoam; echo "FAIL: exit status $status after SIG$sig"; exit 1; }
grep -q "signal .* received: the next step is written" log.thermalDEMFoam \
    || { echo "FAIL: no stop message"; exit 1; }
last=$(ls -d [0-9]* | sort -g | tail -1)
echo "stopped at t = $last"
[ "$last" != 0 ] || { echo "FAIL: nothing was written"; exit 1; }
for f in U p T alpha lagrangian/thermalDEMCloud/position lagrangian/thermalDEMCloud/T \
         uniform/thermalDEMCloud; do
    [ -f "$last/$f" ] || { echo "FAIL: $last/$f was not written"; exit 1; }
done
# the continuation: two more steps from the written state
python3 - "$last" <<'PY'
import re, sys
t = float(sys.argv[1])
f = 'system/controlDict'
s = re.sub(r'\nendTime .*', '\nendTime         %.6g;' % (t + 0.002), open(f).read())
open(f, 'w').write(s)
PY
thermalDEMFoam > log.continue 2>&1 || { tail -20 log.continue; echo "FAIL: the continuation stopped"; exit 1; }
grep -q "restarting 294 particles from .*/$last/lagrangian" log.continue \
    || { echo "FAIL: the continuation did not restart the 294 particles at $last"; exit 1; }
# heatingBed writes 12 digits: the continuation says it is not bit for bit
grep -q "does not continue bit for bit" log.continue \
    || { echo "FAIL: no warning that a restart from writePrecision 12 is not exact"; exit 1; }
echo "PASS: SIG$sig wrote t = $last and the run continued from it"

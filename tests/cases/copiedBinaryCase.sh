#!/usr/bin/env bash
# A tutorial copied out of the project, written in binary: contactConduction copied to
# <workdir> with writeFormat binary runs its own ./Allrun and ./Allclean there (they find the
# project through etc/bashrc's THERMALDEM_PROJECT), so its check.py reads binary lagrangian
# fields. Then the last time converted to ascii (foamFormatConvert) must read back the same
# numbers (tutorials/scripts/foamio.py, its binary and ascii readers).
#   copiedBinaryCase.sh <workdir>
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
work=$1
source "$here/../../etc/bashrc"
rm -rf "$work"; mkdir -p "$(dirname "$work")"
cp -r "$THERMALDEM_PROJECT/tutorials/contactConduction" "$work"
cd "$work"
foamDictionary -entry writeFormat -set binary system/controlDict > /dev/null
./Allclean
./Allrun
last=$(foamListTimes -latestTime 2> /dev/null | tail -1)
cloud=$last/lagrangian/thermalDEMCloud
grep -q "format *binary" "$cloud/T" || { echo "FAIL: $cloud/T is not binary"; exit 1; }
cp -r "$last" binary
foamDictionary -entry writeFormat -set ascii system/controlDict > /dev/null
foamFormatConvert -time "$last" > log.foamFormatConvert 2>&1
grep -q "format *ascii" "$cloud/T" || { echo "FAIL: foamFormatConvert left $cloud/T binary"; exit 1; }
python3 - "$last" <<'PY'
import sys
import foamio   # PYTHONPATH from etc/bashrc
last = sys.argv[1]
files = [('lagrangian/thermalDEMCloud/' + f, foamio.read_list) for f in ('T', 'position', 'U', 'id', 'd')]
files += [('U', foamio.read_internal_field), ('p', foamio.read_internal_field)]
bad = 0
for f, read in files:
    b, a = read('binary/' + f), read(last + '/' + f)
    same = b == a if isinstance(b, list) else False
    # the ascii copy keeps writePrecision 12 digits (5e-12 relative): 1e-10 allows for it
    if not same and isinstance(b, list) and len(a) == len(b):
        flat = lambda v: v if isinstance(v, tuple) else (v,)
        same = all(abs(x - y) <= 1e-10 * max(abs(x), abs(y), 1e-300)
                   for u, w in zip(a, b) for x, y in zip(flat(u), flat(w)))
    print('%-34s %4d values, binary == ascii: %s' % (f, len(b) if isinstance(b, list) else 1, same))
    bad += not same
print('PASS' if not bad else 'FAIL')
sys.exit(1 if bad else 0)
PY

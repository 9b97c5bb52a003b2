#!/usr/bin/env bash
# `make demo` until the simulated grasp mission exists: a walk-through of the core on the
# paper's 219 g coffee can (Table III), through the same CLI a user would call.
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
fa="$here/scripts/flyaware"
py=/usr/bin/python3
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

field() { "$py" -c "import json,sys; d=json.load(sys.stdin); print(json.dumps(eval('d'+sys.argv[1])))" "$1"; }

echo "== FlyAware core walk-through: the canned coffee-bean container (true mass 0.219 kg) =="
echo
echo "1. Pre-sensing (Eq. 3): a fitted box of 0.087 x 0.084 x 0.118 m, shape 'cylinder',"
echo "   density 330 kg/m^3 (roasted coffee beans in a tin: knowledge-base range 300-400)."
prior="$("$fa" object-prior --size 0.087,0.084,0.118 --density 330 --shape cylinder)"
echo "   -> $prior"
m_prior="$(echo "$prior" | field '["mass"]')"
echo
echo "2. The arm holds it below the end effector; the system inertia (Eq. 6-8) and the"
echo "   IAGS gain K_k (Eq. 14) at the carrying pose theta = (0.5, 0.5, 0.5) rad:"
"$py" - "$prior" "$tmp/presensed.json" <<'PY'
import json, sys
prior = json.loads(sys.argv[1])
case = {"object": {"mass": prior["mass"], "inertia": prior["inertia"], "p_EO": [0.0, 0.0, -0.059]},
        "theta": [0.5, 0.5, 0.5]}
json.dump(case, open(sys.argv[2], "w"))
PY
pre="$("$fa" inertia --case "$tmp/presensed.json")"
echo "   -> mass $(echo "$pre" | field '["mass"]') kg, K_k diag $(echo "$pre" | field '["K_k_diag"]')"
echo
echo "3. After the grasp the DOBm observer (Eq. 4) measures 0.219 kg; Eq. (5) rescales the MoI:"
"$py" - "$prior" "$tmp/adapted.json" <<'PY'
import json, sys
prior = json.loads(sys.argv[1])
scale = 0.219 / prior["mass"]
inertia = [[v * scale for v in row] for row in prior["inertia"]]
case = {"object": {"mass": 0.219, "inertia": inertia, "p_EO": [0.0, 0.0, -0.059]},
        "theta": [0.5, 0.5, 0.5]}
json.dump(case, open(sys.argv[2], "w"))
PY
post="$("$fa" inertia --case "$tmp/adapted.json")"
echo "   -> mass $(echo "$post" | field '["mass"]') kg, CoM $(echo "$post" | field '["com"]') m (manipulator frame)"
echo "   -> K_k diag $(echo "$post" | field '["K_k_diag"]'), clamped: $(echo "$post" | field '["clamped"]')"
echo
"$py" - "$m_prior" <<'PY'
import sys
m = float(sys.argv[1])
print("   pre-sensing object-mass error: %+.1f %% of 0.219 kg; total-mass error: %+.2f %%"
      % (100 * (m - 0.219) / 0.219, 100 * (m - 0.219) / (1.379 + 0.219)))
PY
echo
echo "4. How far the arm may move the load: worst-case diag(K_k) for the paper's 400 g,"
echo "   20 cm payload envelope over the joint range [0, 0.8] rad:"
echo "   -> $("$fa" gain-bounds --theta-range 0,0.8)"
echo
echo "The simulated grasp mission will replace this walk-through; the simulator already flies:"
echo "  scripts/experiment hover --controller iags --object coffee_can   (Table II protocol, ~10 s)"

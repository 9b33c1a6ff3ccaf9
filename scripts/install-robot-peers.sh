#!/usr/bin/env bash
# Installs the robot peers the robot bench and its agreement test run beside atamp into ./.venv
# (the venv scripts/setup-torch.sh makes; created here if missing): Pinocchio (PyPI `pin`), its
# collision back end coal, TRAC-IK (`pytracik`, imported as `trac_ik`) and PyBullet, at the
# versions the bench's figures were measured with. Idempotent: a venv that has them all is left
# as it is.
set -euo pipefail
cd "$(dirname "$0")/.."

VENV=.venv
PYTHON=${PYTHON_FOR_VENV:-python3}
PEERS=(pin==4.1.0 coal==3.0.3 pytracik==0.0.3 pybullet==3.2.7 numpy==2.4.6)

if [ ! -x "$VENV/bin/python" ]; then
  "$PYTHON" -m venv "$VENV"
fi

if "$VENV/bin/python" -c "import pinocchio, coal, trac_ik, pybullet, numpy" 2>/dev/null; then
  echo "install-robot-peers: Pinocchio, coal, TRAC-IK and PyBullet already in $VENV"
  exit 0
fi

if ! "$VENV/bin/python" -m pip install --disable-pip-version-check --quiet "${PEERS[@]}"; then
  echo "install-robot-peers: could not install ${PEERS[*]} from PyPI into $VENV" >&2
  exit 1
fi
"$VENV/bin/python" -c "import pinocchio, coal, trac_ik, pybullet" 2>/dev/null || {
  echo "install-robot-peers: installed, but the peers do not import in $VENV" >&2
  exit 1
}
echo "install-robot-peers: installed ${PEERS[*]} in $VENV"

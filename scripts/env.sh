# Sourced by the scripts: shared environment for builds and tests.
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}   # emscripten's acorn-optimizer needs Debian's node-acorn
export EM_CACHE=${EM_CACHE:-$HOME/.cache/mmrl-emscripten}      # Debian's default cache dir is not writable for users
export MMRL_JOBS=${MMRL_JOBS:-$(nproc)}

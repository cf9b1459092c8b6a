# Sourced by the scripts: shared environment for builds and tests.
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}   # emscripten's acorn-optimizer needs Debian's node-acorn
export EM_CACHE=${EM_CACHE:-$HOME/.cache/mmrl-emscripten}      # Debian's default cache dir is not writable for users
export MMRL_JOBS=${MMRL_JOBS:-$(nproc)}
# The Node.js and npm that scripts/setup-node.sh installs when the machine's are missing or too old
# (the directory may not exist yet: set-up creates it). Debian's emscripten keeps its /usr/bin/node.
mmrl_tools_bin=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/.tools/bin
case ":$PATH:" in *":$mmrl_tools_bin:"*) ;; *) export PATH=$mmrl_tools_bin:$PATH ;; esac
unset mmrl_tools_bin
# Debian's node trusts the system's CA store; the npm registry's build has only its own, so give it the
# system's too (a network with its own CA, as behind a TLS-inspecting proxy, then works for npm as well).
if [ -z "${NODE_EXTRA_CA_CERTS:-}" ] && [ -f /etc/ssl/certs/ca-certificates.crt ]; then
  export NODE_EXTRA_CA_CERTS=/etc/ssl/certs/ca-certificates.crt
fi

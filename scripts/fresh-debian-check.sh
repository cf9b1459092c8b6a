#!/usr/bin/env bash
# Proves the README's quick start on a fresh Debian 12. It builds a minimal bookworm root with
# `debootstrap --variant=minbase` (the host's apt sources, apt network settings and CA certificates
# carried in, so it works behind the same network as the host), installs git and ca-certificates,
# clones this repository's HEAD into it with ../shared beside it (read-only), and runs the README's
# two commands as root in a chroot with a clean environment: scripts/test.sh to its summary line,
# then scripts/demo.sh until the page answers on localhost (then the server is stopped).
# Prints the times and the number of packages installed; the logs go to build/logs/fresh-debian/.
#
#   sudo scripts/fresh-debian-check.sh [--keep]
#
# --keep leaves the root (MMRL_FRESH_ROOT, default a new /var/tmp/mmrl-fresh-debian.XXXXXX) in place,
# unmounted. MMRL_DEBIAN_MIRROR overrides the mirror debootstrap uses (default: the host's bookworm
# source). MMRL_DEMO_TIMEOUT (s, default 1800) bounds the wait for the demo page.
set -euo pipefail
{ # One block, read whole before it runs: the script may change on disk (a checkout) while it runs.
repo=$(cd "$(dirname "$0")/.." && pwd)
keep=0
for a in "$@"; do
  case $a in --keep) keep=1 ;; *) echo "usage: $0 [--keep]" >&2; exit 2 ;; esac
done
[ "$(id -u)" -eq 0 ] || { echo "fresh-debian: needs root (debootstrap, mounts, chroot)" >&2; exit 1; }

say() { echo "fresh-debian: $*"; }
elapsed() { local s=$1; printf '%dm%02ds' $((s / 60)) $((s % 60)); }
count_packages() { chroot "$root" dpkg-query -W -f='${db:Status-Abbrev}\n' | grep -c '^ii'; }

commit=$(git -C "$repo" rev-parse HEAD)
[ -z "$(git -C "$repo" status --porcelain --untracked-files=no)" ] ||
  say "note: uncommitted changes in $repo are not tested (the root gets commit ${commit:0:12})"
shared=""; [ -d "$repo/../shared" ] && shared=$(cd "$repo/../shared" && pwd)
logs=$repo/build/logs/fresh-debian; mkdir -p "$logs"; rm -f "$logs"/*.log "$logs/setup.seconds"

if ! command -v debootstrap >/dev/null; then
  say "installing debootstrap"
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap >/dev/null
fi

root=${MMRL_FRESH_ROOT:-$(mktemp -d /var/tmp/mmrl-fresh-debian.XXXXXX)}
mkdir -p "$root"; chmod 755 "$root"   # it becomes /: mktemp's 0700 would lock out apt's _apt user
[ -z "$(ls -A "$root")" ] || { echo "fresh-debian: $root is not empty" >&2; exit 1; }

# Clean-up, also on failure or interruption: stop what still runs in the root, unmount, remove.
demo_pid=""
cleanup() {
  local rc=$?
  set +e
  [ -n "$demo_pid" ] && kill -TERM -- "-$demo_pid" 2>/dev/null
  local p pids=()
  for p in /proc/[0-9]*; do
    [ "$(readlink "$p/root" 2>/dev/null)" = "$root" ] && pids+=("${p#/proc/}")
  done
  if ((${#pids[@]})); then kill -TERM "${pids[@]}" 2>/dev/null; sleep 2; kill -KILL "${pids[@]}" 2>/dev/null; fi
  findmnt -rn -o TARGET | grep -F "$root/" | sort -r | while read -r m; do
    umount "$m" 2>/dev/null || umount -l "$m"
  done
  if findmnt -rn -o TARGET | grep -qF "$root/"; then
    echo "fresh-debian: mounts are left under $root: not removing it" >&2
  elif [ "$keep" -eq 1 ]; then
    say "root kept at $root"
  else
    rm -rf --one-file-system "$root"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap '[[ $- == *e* ]] && echo "fresh-debian: failed at line $LINENO: $BASH_COMMAND" >&2' ERR
trap 'exit 130' INT TERM

# The host's bookworm mirror (first one its apt sources name), its proxy if apt has one.
mirror=${MMRL_DEBIAN_MIRROR:-$(apt-get indextargets --format '$(REPO_URI) $(RELEASE)' 'Created-By: Packages' 2>/dev/null |
  awk '$2 == "bookworm" { sub(/\/$/, "", $1); print $1; exit }')}
mirror=${mirror:-http://deb.debian.org/debian}
proxy_env=()
for v in http_proxy https_proxy no_proxy HTTP_PROXY HTTPS_PROXY NO_PROXY; do
  [ -n "${!v:-}" ] && proxy_env+=("$v=${!v}")
done
apt_proxy=$(apt-config shell P Acquire::http::Proxy | sed -E "s/^P='(.*)'$/\1/")
[ -n "$apt_proxy" ] && [ -z "${http_proxy:-}" ] && export http_proxy=$apt_proxy

t0=$SECONDS
say "debootstrap --variant=minbase bookworm $root $mirror"
debootstrap --variant=minbase bookworm "$root" "$mirror" > "$logs/debootstrap.log" 2>&1 ||
  { tail -20 "$logs/debootstrap.log"; echo "fresh-debian: debootstrap failed" >&2; exit 1; }
t_debootstrap=$((SECONDS - t0))
n_minbase=$(count_packages)

# Carry in the host's apt sources (and the keyrings they name), apt's network settings and CA certificates.
rm -f "$root/etc/apt/sources.list"
sources=()
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources; do
  if [ -f "$f" ] && grep -qE '^[^#]*bookworm' "$f"; then sources+=("$f"); fi
done
if ((${#sources[@]})); then
  for f in "${sources[@]}"; do
    mkdir -p "$root$(dirname "$f")"; cp "$f" "$root$f"
    for k in $(grep -oiE 'signed-by[=:] *[^] ]+' "$f" | sed -E 's/^[^=:]*[=:] *//'); do
      if [ -f "$k" ] && [ ! -e "$root$k" ]; then mkdir -p "$root$(dirname "$k")"; cp "$k" "$root$k"; fi
    done
  done
else
  printf 'deb %s bookworm main\ndeb %s bookworm-updates main\ndeb http://deb.debian.org/debian-security bookworm-security main\n' \
    "$mirror" "$mirror" > "$root/etc/apt/sources.list"
fi
apt-config dump | grep -E '^Acquire::((https?|ftp)::(Proxy|CaInfo|Verify)|Check-Valid-Until|Check-Date)' \
  > "$root/etc/apt/apt.conf.d/00host-network" || true
if compgen -G '/usr/local/share/ca-certificates/*' >/dev/null; then
  cp -r /usr/local/share/ca-certificates/. "$root/usr/local/share/ca-certificates/"
fi
cp /etc/resolv.conf "$root/etc/resolv.conf"
[ -s "$root/etc/hosts" ] || printf '127.0.0.1\tlocalhost\n::1\t\tlocalhost ip6-localhost ip6-loopback\n' > "$root/etc/hosts"

mount -t proc proc "$root/proc"
mount --rbind /sys "$root/sys"; mount --make-rslave "$root/sys"
mount --rbind /dev "$root/dev"; mount --make-rslave "$root/dev"
mount -t tmpfs -o mode=1777,nosuid,nodev shm "$root/dev/shm"
mkdir -p "$root/work/mmrl"
if [ -n "$shared" ]; then
  mkdir -p "$root/work/shared"
  mount --bind "$shared" "$root/work/shared"; mount -o remount,bind,ro "$root/work/shared"
else
  say "note: no ../shared beside $repo: the tests on real data are not run"
fi

# As a new user: a clean login environment (plus the host's proxy variables, if any).
in_root() {
  chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin "${proxy_env[@]}" "$@" < /dev/null
}

t0=$SECONDS
say "apt-get install git ca-certificates"
{ in_root apt-get update && in_root DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends git ca-certificates; } \
  > "$logs/base.log" 2>&1 || { tail -20 "$logs/base.log"; echo "fresh-debian: installing git failed" >&2; exit 1; }
t_base=$((SECONDS - t0))
n_base=$(count_packages)

git clone -q --no-hardlinks --no-checkout "$repo" "$root/work/mmrl"
git -C "$root/work/mmrl" checkout -q --detach "$commit"
say "cloned ${commit:0:12} into $root/work/mmrl${shared:+, ../shared read-only beside it}"

# 1. scripts/test.sh: its set-up time is until set-up prints "setup: ok".
say "scripts/test.sh (log: $logs/test.log)"
t0=$SECONDS; t_setup=""
set +e
in_root bash -c 'cd /work/mmrl && scripts/test.sh' 2>&1 | tee "$logs/test.log" |
  while IFS= read -r line; do
    printf '%s\n' "$line"
    [ "$line" = "setup: ok" ] && [ ! -f "$logs/setup.seconds" ] && echo $((SECONDS - t0)) > "$logs/setup.seconds"
  done
test_rc=${PIPESTATUS[0]}
set -e
t_test_all=$((SECONDS - t0))
t_setup=$(cat "$logs/setup.seconds" 2>/dev/null || echo "")
rm -f "$logs/setup.seconds"
summary=$(grep -E '^tests: [0-9]+ passed, [0-9]+ failed' "$logs/test.log" | tail -1 || true)
n_setup=$(count_packages)
node_debian=$(in_root sh -c '/usr/bin/node --version 2>/dev/null || echo none')
node_scripts=$(in_root bash -c 'cd /work/mmrl && source scripts/env.sh && echo "$(node --version) ($(command -v node)), npm $(npm --version)"' 2>/dev/null || echo none)

# 2. scripts/demo.sh until the page answers on localhost, on a port free on this machine.
port=18080
while (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; do port=$((port + 1)); done
say "scripts/demo.sh with PORT=$port (log: $logs/demo.log)"
t0=$SECONDS
setsid chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb PORT="$port" \
  PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin "${proxy_env[@]}" \
  bash -c 'cd /work/mmrl && exec scripts/demo.sh' > "$logs/demo.log" 2>&1 < /dev/null &
demo_pid=$!
demo=""
while [ $((SECONDS - t0)) -lt "${MMRL_DEMO_TIMEOUT:-1800}" ] && kill -0 "$demo_pid" 2>/dev/null; do
  if in_root curl -fsS -o /tmp/page.html "http://localhost:$port/" 2>/dev/null &&
     grep -q '<title>mmrl' "$root/tmp/page.html"; then
    t_demo=$((SECONDS - t0))
    manifest=$(in_root curl -fsS -o /dev/null -w '%{http_code}' "http://localhost:$port/manifest.json" || echo failed)
    wasm=$(in_root curl -fsS -o /dev/null -w '%{http_code} %{size_download}' "http://localhost:$port/wasm/mmrl.wasm" || echo failed)
    demo="http://localhost:$port/ answered after $(elapsed "$t_demo"): $(grep -o '<title>[^<]*' "$root/tmp/page.html" | sed 's/<title>//'); manifest.json $manifest; wasm/mmrl.wasm $wasm bytes"
    break
  fi
  sleep 2
done
kill -TERM -- "-$demo_pid" 2>/dev/null || true
wait "$demo_pid" 2>/dev/null || true
demo_pid=""
[ -n "$demo" ] || { tail -30 "$logs/demo.log"; demo="FAILED: the page did not answer (log: $logs/demo.log)"; }

echo
say "commit ${commit:0:12}; Debian $(cat "$root/etc/debian_version") minbase root; mirror $mirror"
say "packages: $n_minbase after debootstrap, $n_base with git + ca-certificates, $n_setup after set-up ($((n_setup - n_base)) installed by scripts/setup.sh)"
say "node: Debian's /usr/bin/node $node_debian (emscripten's); the scripts' $node_scripts"
setup_text="did not finish"; [ -n "$t_setup" ] && setup_text=$(elapsed "$t_setup")
say "times: debootstrap $(elapsed "$t_debootstrap"), git + ca-certificates $(elapsed "$t_base"), set-up $setup_text, tests $(elapsed $((t_test_all - ${t_setup:-0}))) (scripts/test.sh $(elapsed "$t_test_all") in all)"
say "test: ${summary:-no summary line (exit $test_rc)}"
say "demo: $demo"
if [ "$test_rc" -eq 0 ] && [ -n "$summary" ] && [[ $demo != FAILED* ]]; then
  say ok
else
  say FAILED; exit 1
fi
exit 0
}

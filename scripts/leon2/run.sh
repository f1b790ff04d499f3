#!/usr/bin/env bash
# Runs a LEON2 image under QEMU, optionally counting instructions between the markers.
# Usage: scripts/leon2/run.sh [--user|--bare] [--count FILE] IMAGE.elf
#   --user (default)  qemu-sparc -cpu LEON2 (stdin/stdout are the program's; exit status passed on)
#   --bare            qemu-system-sparc -M leon3_generic -cpu LEON2 -m 64M with the boot ROM;
#                     the UART is stdin/stdout; the guest prints "leon2: exit N" at the end
#   --serial-tcp PORT (bare) connect the UART to a host program listening on 127.0.0.1:PORT
#                     (TCP_NODELAY: about 0.4 ms per round trip; without it Nagle costs ~40 ms)
#   --count FILE      load the icount plugin (markers leon2_mark_begin/leon2_mark_end) and write
#                     its per-interval counts to FILE (see scripts/leon2/cycles.sh)
# Exit status 77 (CTest: skipped) when QEMU is missing, with the Debian package to install.
set -euo pipefail
source "$(dirname "$0")/common.sh"
MODE=user COUNT="" PORT=""
while (($#)); do
  case "$1" in
    --user) MODE=user ;;
    --bare) MODE=bare ;;
    --count) COUNT=$2; shift ;;
    --serial-tcp) PORT=$2; shift ;;
    -*) echo "run.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
  shift
done
IMAGE=${1:?usage: run.sh [--user|--bare] [--count FILE] IMAGE.elf}
if [[ $MODE == user ]]; then QEMU=qemu-sparc PKG=qemu-user; else QEMU=qemu-system-sparc PKG=qemu-system-sparc; fi
if ! command -v $QEMU >/dev/null 2>&1; then
  echo "run.sh: $QEMU not found: install the Debian package $PKG (scripts/install-deps.sh --leon2)" >&2
  exit 77
fi
PLUGIN=()
if [[ -n "$COUNT" ]]; then
  so=$("$LEON2_DIR/build-plugin.sh")
  sym() { ${LEON2_BINPFX}nm "$IMAGE" | awk -v s="$1" '$3 == s { print $1 }'; }
  b=$(sym leon2_mark_begin) e=$(sym leon2_mark_end)
  [[ -n "$b" && -n "$e" ]] || { echo "run.sh: $IMAGE has no leon2_mark_begin/leon2_mark_end" >&2; exit 2; }
  PLUGIN=(-plugin "$so,begin=$b,end=$e,out=$COUNT")
fi
if [[ $MODE == user ]]; then
  exec qemu-sparc -cpu LEON2 "${PLUGIN[@]}" "$IMAGE"
fi
"$LEON2_DIR/build-rt.sh" bare
if [[ -n "$PORT" ]]; then
  CONSOLE=(-display none -monitor none -chardev "socket,id=s0,host=127.0.0.1,port=$PORT,nodelay=on" -serial chardev:s0)
else
  CONSOLE=(-nographic -monitor none)
fi
exec qemu-system-sparc -M leon3_generic -cpu LEON2 -m 64M "${CONSOLE[@]}" \
  -bios "$LEON2_BUILD/rt-bare/rom.bin" -kernel "$IMAGE" "${PLUGIN[@]}"

#!/usr/bin/env bash
# The package test (label: package): builds the Debian package from a built tree, checks what it holds
# and what it declares, runs lintian, then unpacks it into a scratch root and runs the installed
# programs there with the source tree, the build tree and the shared third-party data hidden, from an
# unrelated folder: the simulated camera sim:back, every installed example routine, and the GUI.
# usage: check-deb.sh BUILD_DIR [WITH_GUI]
set -euo pipefail
build_dir=$(realpath "$1")
with_gui="${2:-1}"
[[ "$with_gui" == "1" || "$with_gui" == "ON" ]] && with_gui=1 || with_gui=0
source_dir=$(realpath "$(dirname "$0")/..")
cache_value() { sed -n "s/^$1:[A-Z]*=//p" "$build_dir/CMakeCache.txt"; }
shared_dir=$(realpath -m "$(cache_value BATH_SHARED_DATA_DIR)")
project_version=$(cache_value CMAKE_PROJECT_VERSION)
fail() { echo "check-deb: $*" >&2; exit 1; }

cd "$build_dir"
rm -rf packages
cpack -G DEB >cpack.log 2>&1 || { cat cpack.log; fail "cpack failed"; }
deb=$(ls packages/*.deb | head -n 1)
echo "package: $deb"
dpkg-deb --info "$deb" | sed -n '/Package:/,$p'
dpkg-deb -c "$deb" >deb-contents.txt

# --- What the package holds.
expect=(./usr/bin/bathassist-cli ./usr/share/man/man1/bathassist-cli.1.gz
        ./usr/share/bash-completion/completions/bathassist-cli
        ./usr/share/applications/bathassist.desktop ./usr/share/icons/hicolor/scalable/apps/bathassist.svg
        ./usr/share/doc/bathassist/copyright ./usr/share/doc/bathassist/changelog.gz
        ./usr/share/doc/bathassist/README.md ./usr/share/doc/bathassist/docs/carer-guide.md
        ./usr/share/bathassist/meshes/odedstein_human_man.obj
        ./usr/share/bathassist/meshes/odedstein_human_man.obj.license)
for example in "$source_dir"/data/examples/*.bathroutine; do
  expect+=("./usr/share/bathassist/examples/$(basename "$example")")
done
((with_gui)) && expect+=(./usr/bin/bathassist ./usr/share/man/man1/bathassist.1.gz)
for f in "${expect[@]}"; do
  grep -q " $f\$" deb-contents.txt || fail "missing from package: $f"
done
# Only the body mesh the default camera needs, not every shared mesh.
mesh_count=$(grep -c '/usr/share/bathassist/meshes/.*\.obj$' deb-contents.txt || true)
((mesh_count == 1)) || fail "expected one body mesh in the package, found $mesh_count"

# --- What it declares.
version=$(dpkg-deb -f "$deb" Version)
[[ "$version" == "$project_version" ]] || fail "package version $version is not the project's $project_version"
depends=$(dpkg-deb -f "$deb" Depends)
[[ "$depends" == *libc6* ]] || fail "Depends lacks what shlibdeps finds (libc6): $depends"
if ((with_gui)); then
  [[ "$depends" == *libqt6* ]] || fail "package does not depend on Qt 6"
  [[ "$(dpkg-deb -f "$deb" Recommends)" == *libqt6svg6* ]] || fail "package does not recommend the Qt SVG plugins"
fi
[[ "$depends" != *libqt5* ]] || fail "package depends on Qt 5"

# --- lintian: no errors and no warnings.
command -v lintian >/dev/null || fail "lintian is not installed (scripts/install-deps installs it)"
lintian_rc=0
lintian --info --fail-on error,warning "$deb" >lintian.log 2>&1 || lintian_rc=$?
cat lintian.log
((lintian_rc == 0)) || fail "lintian reports the errors or warnings above (or failed: exit $lintian_rc)"

# --- Unpack into a scratch root.
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for hidden in "$source_dir" "$build_dir" "$shared_dir"; do
  [[ "$scratch/" != "$hidden/"* ]] || fail "the scratch folder $scratch lies inside $hidden, which is hidden"
done
root="$scratch/root"
dpkg-deb -x "$deb" "$root"
changelog_version=$(gzip -dc "$root/usr/share/doc/bathassist/changelog.gz" | sed -n '1s/^bathassist (\([^)]*\)).*/\1/p')
[[ "$changelog_version" == "$version" ]] || fail "changelog's newest entry is $changelog_version, the package is $version"

# No path of this machine's trees is compiled into the installed programs.
for program in "$root"/usr/bin/*; do
  for tree in "$source_dir" "$build_dir" "$shared_dir"; do
    if grep -qF -- "$tree" "$program"; then fail "$(basename "$program") names $tree"; fi
  done
done

# --- The manual page of bathassist-cli has every sub-command and every option each one's --help names.
LC_ALL=C.UTF-8 MANWIDTH=200 man -l "$root/usr/share/man/man1/bathassist-cli.1.gz" >"$scratch/cli.man.txt" 2>"$scratch/man.err"
[[ ! -s "$scratch/man.err" ]] || fail "man reports: $(cat "$scratch/man.err")"
mapfile -t commands < <("$root/usr/bin/bathassist-cli" --help | sed -n '/^ *\(sub\)\?commands:/I,/^$/p' |
                         sed -nE 's/^ +([a-z][a-z0-9-]*)( {2,}.*)?$/\1/p')
((${#commands[@]} >= 1)) || fail "no sub-commands in bathassist-cli --help"
for c in "${commands[@]}"; do
  grep -q "^   $c\$" "$scratch/cli.man.txt" || fail "the manual page has no section for the sub-command $c"
  for option in $("$root/usr/bin/bathassist-cli" "$c" --help | grep -oE -- '--[a-z][a-z0-9-]*' | sort -u); do
    grep -qF -- "$option" "$scratch/cli.man.txt" || fail "the manual page lacks $c's option $option"
  done
done
echo "manual page: ${#commands[@]} sub-commands: ${commands[*]}"

# --- Run the installed programs where nothing of this machine's trees can be reached.
mkdir -p "$scratch/elsewhere" "$scratch/home" "$scratch/empty"
cat >"$scratch/run-installed.sh" <<'EOS'
set -euo pipefail
root="$1" source_dir="$2" with_gui="$3"
fail() { echo "check-deb (installed): $*" >&2; exit 1; }
[[ ! -e "$source_dir/CMakeLists.txt" ]] || fail "the source tree is still visible"
cd "$(dirname "$root")/elsewhere"
export PATH="$root/usr/bin:/usr/bin:/bin" LD_LIBRARY_PATH="$root/usr/lib:$root/usr/lib/x86_64-linux-gnu"
export HOME="$(dirname "$root")/home" XDG_CONFIG_HOME="$(dirname "$root")/home/config"
export XDG_DATA_HOME="$(dirname "$root")/home/data" LC_ALL=C.UTF-8
unset BATH_DATA_DIR BATH_MESH_DIR BATH_SESSIONS_DB
run() {  # runs the installed CLI, prints its summary, fails unless it sent poses
  local out
  out=$(bathassist-cli run --camera sim:back --arm sim --duration 2 --no-session "$@" 2>&1) || { echo "$out"; fail "run $* failed"; }
  echo "$out" | grep -E 'routine  |poses sent|halts  '
  echo "$out" | grep -qE 'poses sent +[1-9]' || { echo "$out"; fail "run $* sent no poses"; }
}
echo "== bathassist-cli run --camera sim:back --arm sim --duration 2 --no-session"
run
for example in "$root"/usr/share/bathassist/examples/*.bathroutine; do
  echo "== ... --routine ${example#"$root"}"
  run --routine "$example"
done
# The check can fail: with the data folder pointed at an empty folder, sim:back says what is missing.
if out=$(BATH_DATA_DIR="$(dirname "$root")/empty" bathassist-cli run --camera sim:back --arm sim --duration 1 --no-session 2>&1); then
  fail "sim:back started without its body mesh"
fi
echo "$out" | grep -q "no body mesh at $(dirname "$root")/empty/meshes/" || fail "unclear message without the mesh: $out"
echo "== without the mesh: $out"
if [[ "$with_gui" == 1 ]]; then
  export QT_QPA_PLATFORM=offscreen
  # Pressing Start needs the camera, the arm and the body area found on the installed mesh: wait for
  # it (a loaded machine may take a while), then end the program.
  echo "== bathassist --routine back-waves.bathroutine --start (offscreen)"
  bathassist --routine "$root/usr/share/bathassist/examples/back-waves.bathroutine" --start >gui.log 2>&1 &
  gui=$!
  for _ in $(seq 1 300); do
    grep -q "started the routine" gui.log && break
    kill -0 "$gui" 2>/dev/null || { cat gui.log; fail "the GUI ended before it started the example routine"; }
    sleep 0.2
  done
  kill "$gui" 2>/dev/null || true
  wait "$gui" 2>/dev/null || true
  grep -q "started the routine" gui.log || { cat gui.log; fail "the GUI did not start the example routine within 60 s"; }
  echo "started the routine"
  echo "== bathassist --screenshot window.png (offscreen)"
  out=$(timeout 60 bathassist --screenshot "$PWD/window.png" 2>&1) || { echo "$out"; fail "the GUI did not start and quit"; }
  echo "$out"
  [[ -s window.png ]] || fail "the GUI saved no screenshot"
fi
echo "installed programs ok"
EOS
inside=(bash "$scratch/run-installed.sh" "$root" "$source_dir" "$with_gui")
# A private mount namespace with empty folders mounted over the trees: the installed programs could not
# reach a file there even through a compiled-in path.
# The build tree first: it usually lies inside the source tree, whose mount would hide its mount point.
hide="mount -t tmpfs none '$build_dir'"
[[ -d "$shared_dir" ]] && hide+=" && mount -t tmpfs none '$shared_dir'"
hide+=" && mount -t tmpfs none '$source_dir'"
unshare_flags=(--mount)
[[ "$(id -u)" == 0 ]] || unshare_flags+=(--map-root-user)
if unshare "${unshare_flags[@]}" true 2>/dev/null; then
  unshare "${unshare_flags[@]}" bash -c "$hide && exec \"\$@\"" _ "${inside[@]}"
else
  # Without namespaces (some containers), the trees stay in place but nothing points at them.
  echo "check-deb: note: cannot make a mount namespace here; the trees are not hidden, only not referenced"
  bash "$scratch/run-installed.sh" "$root" /nonexistent "$with_gui"
fi
echo "package ok"

#!/usr/bin/env bash
# Builds the Debian package from a built tree and checks that it holds what a user needs.
set -euo pipefail
build_dir="$1"
with_gui="${2:-1}"
cd "$build_dir"
rm -rf packages
cpack -G DEB >cpack.log 2>&1 || { cat cpack.log; exit 1; }
deb=$(ls packages/*.deb | head -n 1)
echo "package: $deb"
dpkg-deb --info "$deb" | sed -n '/Package:/,$p'
dpkg-deb -c "$deb" | tee deb-contents.txt
expect=(./usr/bin/bathassist-cli ./usr/share/bash-completion/completions/bathassist-cli
        ./usr/share/applications/bathassist.desktop
        ./usr/share/icons/hicolor/scalable/apps/bathassist.svg)
if [[ "$with_gui" == "1" || "$with_gui" == "ON" ]]; then expect+=(./usr/bin/bathassist); fi
for f in "${expect[@]}"; do
  grep -q " $f\$" deb-contents.txt || { echo "missing from package: $f"; exit 1; }
done
dpkg-deb -f "$deb" Depends | grep -q libqt6 || { echo "package does not depend on Qt 6"; exit 1; }
if dpkg-deb -f "$deb" Depends | grep -q libqt5; then echo "package depends on Qt 5"; exit 1; fi
echo "package ok"

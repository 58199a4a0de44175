#!/usr/bin/env bash
# Writes a program's manual page from its own --help (help2man), gzip -9n compressed as Debian wants.
# usage: make-manpage.sh HELP2MAN PROGRAM NAME-LINE INCLUDE.h2m OUT.1.gz
# For bathassist-cli the page also gets one sub-section per sub-command, from `PROGRAM CMD --help`; the
# sub-commands are read from the indented "name  summary" lines under the "commands:" heading of
# `PROGRAM --help` (any capitalisation, "subcommands:" too), so a new command needs no edit here.
set -euo pipefail
help2man="$1" program="$2" name_line="$3" include="$4" out="$5"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The pages are written in English whatever the builder's language or saved GUI settings are.
export LC_ALL=C.UTF-8 LANGUAGE= XDG_CONFIG_HOME="$work/config" XDG_RUNTIME_DIR="$work/runtime"
export QT_QPA_PLATFORM=offscreen
mkdir -m 0700 "$work/runtime"
# "Other" sections appear in the order met: the sub-commands first, then the include file's.
: >"$work/page.h2m"

# roff, preformatted: backslashes and leading control characters escaped, hyphens as minus signs so
# that options copied from the page still work, and characters beyond ASCII (±, ×) as groff's \[uXXXX]
# escapes, which groff reads whatever the page's encoding is taken to be.
roff_text() {
  sed -e 's/\\/\\e/g' -e 's/-/\\-/g' -e "s/^\([.']\)/\\\\\&\1/" |
    perl -CS -pe 's/([^\x00-\x7f])/sprintf("\\[u%04X]", ord($1))/ge'
}

if [[ "$(basename "$program")" == bathassist-cli ]]; then
  mapfile -t commands < <("$program" --help | sed -n '/^ *\(sub\)\?commands:/I,/^$/p' |
                           sed -nE 's/^ +([a-z][a-z0-9-]*)( {2,}.*)?$/\1/p')
  if ((${#commands[@]} == 0)); then
    echo "make-manpage: no sub-commands found in '$program --help'" >&2
    exit 1
  fi
  {
    echo "[COMMANDS]"
    echo "Every sub-command takes \\fB\\-\\-help\\fR, which prints what follows."
    for c in "${commands[@]}"; do
      echo ".SS $c"
      echo ".nf"
      "$program" "$c" --help | roff_text
      echo ".fi"
    done
  } >>"$work/page.h2m"
fi
cat "$include" >>"$work/page.h2m"

# --locale: help2man writes the programs' UTF-8 (▸, …) as "?" unless told the locale's encoding.
"$help2man" --no-info --locale=C.UTF-8 --name="$name_line" --include="$work/page.h2m" \
  --output="$work/page.1" "$program"
gzip -9n -c "$work/page.1" >"$out"

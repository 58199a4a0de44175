#!/usr/bin/env bash
# Every sub-command of bathassist-cli refuses what it does not understand (issue 22): for each
# command of the parser's own table (`bathassist-cli completion table`) a mistyped option, a stray
# word, every numeric option malformed and out of range, every choice wrong, every required option
# missing, a once-only option repeated and a value missing exit 2 with one line naming the option, and
# nothing moves: a DDS peer listening on the refused runs' domain receives no pose, no session
# database and no output file appears. --help lists exactly the table's options; the bash
# completion offers exactly them.
set -u
: "${BATH_CLI:?}" "${BATH_WORK_DIR:?}"
work="$BATH_WORK_DIR/options"
rm -rf "$work" && mkdir -p "$work"
export BATH_SESSIONS_DB="$work/default-sessions.db"  # where a run would record without --session-db
failures=0
cases=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

table=$("$BATH_CLI" completion table) || fail "completion table exited non-zero"
rows=$(grep -v '^#' <<<"$table")
commands=$(cut -f1 <<<"$rows" | sort -u)
[ -n "$commands" ] || { echo "FAIL: empty option table"; exit 1; }
# The top-level help lists exactly the table's commands.
listed=$("$BATH_CLI" --help | awk '/^Commands:/ { on = 1; next } /^$/ { on = 0 } on { print $1 }' | sort)
[ "$listed" = "$commands" ] || fail "bathassist-cli --help lists [$listed], the table has [$commands]"

# Valid values of the options each command needs, so that every case is refused for the one thing
# it tests. run streams to DDS (the peer below would see any pose) and records nowhere but $work.
domain=$((150 + $$ % 50))
declare -A base=(
  [bench]=""
  [completion]="FORMAT bash --out $work/completion.bash"
  [eval]="--experiment static-box --frames 1 --record-db $work/eval.db"
  [fit]="--camera sim:box-static --region preset:back --path sinusoid --out $work/fit.csv"
  [plan]="--path sinusoid --out $work/plan.csv"
  [record]="--camera sim:box-static --frames 2 --out $work/recording"
  [report]="--session 1 --db $work/report.db"
  [run]="--arm dds --domain $domain --duration 2 --log $work/run.log --session-db $work/run.db"
  [sessions]="--db $work/sessions.db"
)
for c in $commands; do
  [ "${base[$c]+set}" = set ] || fail "no base arguments for the new command $c: add it to this test"
done

# args CMD [OPTION]: the base arguments of CMD without OPTION (and its value); FORMAT stands for
# the positional word.
args() {
  local -a words=(${base[$1]}) out=()
  local i=0
  while [ $i -lt ${#words[@]} ]; do
    local w=${words[$i]} v=${words[$((i + 1))]:-}
    if [ "$w" = "--${2:-}" ] || { [ "$w" = "${2:-}" ] && [ "$w" = FORMAT ]; }; then :
    elif [ "$w" = FORMAT ]; then out+=("$v")
    elif [[ "$v" == --* || -z "$v" ]]; then out+=("$w"); i=$((i - 1))
    else out+=("$w" "$v"); fi
    i=$((i + 2))
  done
  [ ${#out[@]} -eq 0 ] || printf '%s\n' "${out[@]}"
}

# refused NEEDLE CMD ARGS...: exit 2, nothing on stdout, exactly one line on stderr containing NEEDLE.
refused() {
  local needle=$1 cmd=$2 out err rc
  shift 2
  cases=$((cases + 1))
  out=$("$BATH_CLI" "$cmd" "$@" 2>"$work/err"); rc=$?
  err=$(cat "$work/err")
  [ "$rc" -eq 2 ] || { fail "$cmd $*: exit $rc, not 2 (stderr: $err)"; return; }
  [ -z "$out" ] || fail "$cmd $*: printed on stdout: $out"
  [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || fail "$cmd $*: not one line: $err"
  [[ "$err" == "bathassist-cli $cmd: "*"$needle"* ]] || fail "$cmd $*: message lacks '$needle': $err"
}

peer="$(dirname "$BATH_CLI")/../tests/tools/bath_dds_peer"
peer_pid=""
if [ -x "$peer" ]; then
  "$peer" --domain "$domain" --count 1 --start-timeout 3600 >"$work/peer.out" 2>&1 &
  peer_pid=$!
fi

# The issue's own example, and an option like none of the command's.
refused "unknown option --obstcale; did you mean --obstacle?" run --camera sim:box-static --arm sim --duration 2 \
  --no-session --obstcale 0.5,0.5,0.1
refused "unknown option --no-such-option; see --help" run --no-such-option

for c in $commands; do
  mapfile -t b < <(args "$c")
  first=$(awk -F'\t' -v c="$c" '$1 == c && $2 ~ /^--/ { print $2; exit }' <<<"$rows")
  if [ -n "$first" ]; then
    # A typo: the option's 2nd and 3rd letters swapped (--camera -> --cmaera).
    n=${first#--}
    if [ ${#n} -ge 3 ]; then typo="--${n:0:1}${n:2:1}${n:1:1}${n:3}"; else typo="--${n:1:1}${n:0:1}"; fi
    refused "unknown option $typo; did you mean $first?" "$c" "${b[@]}" "$typo" x
  fi
  refused "unexpected argument \"stray\"" "$c" "${b[@]}" stray
  # Every number malformed and out of range, every choice wrong, every required option missing.
  while IFS=$'\t' read -r _ opt kind _ _ outside choices props; do
    [[ "$props" == *positional* ]] && continue
    mapfile -t rest < <(args "$c" "${opt#--}")
    case $kind in
      integer | real)
        refused "$opt 1x: not a" "$c" "${rest[@]}" "$opt" 1x
        [ "$outside" = - ] && fail "$c $opt: a number without a range"
        refused "$opt $outside: out of range" "$c" "${rest[@]}" "$opt" "$outside"
        ;;
      choice)
        refused "$opt bogus: not one of ${choices//,/, }" "$c" "${rest[@]}" "$opt" bogus
        ;;
    esac
    [[ "$props" == *required* ]] && refused "$opt" "$c" "${rest[@]}"
  done < <(awk -F'\t' -v c="$c" '$1 == c' <<<"$rows")
  # Repeats and missing values go through one check for all options: once per command, on its
  # first once-only valued option and its first flag.
  valued=$(awk -F'\t' -v c="$c" '$1 == c && $2 ~ /^--/ && $3 != "flag" && $8 !~ /repeatable/ { print $2; exit }' <<<"$rows")
  if [ -n "$valued" ]; then
    mapfile -t rest < <(args "$c" "${valued#--}")
    refused "$valued needs a value" "$c" "${rest[@]}" "$valued"
    refused "$valued given 2 times" "$c" "${rest[@]}" "$valued" 1 "$valued" 2
  fi
  flag=$(awk -F'\t' -v c="$c" '$1 == c && $3 == "flag" { print $2; exit }' <<<"$rows")
  if [ -n "$flag" ]; then
    refused "$flag takes no value" "$c" "${b[@]}" "$flag=1"
    refused "$flag given 2 times" "$c" "${b[@]}" "$flag" "$flag"
  fi
done
# Once each (every option goes through the same check): "nan", an empty value.
refused "--duration nan: not a number" run --duration=nan
refused "--camera: empty value" fit --camera= --region preset:back --path sinusoid --out "$work/fit.csv"
refused "FORMAT zsh: not one of bash, table" completion zsh
refused "FORMAT is required" completion
refused "--routine and --path: give one or the other, not both" run --routine r.json --path sinusoid
refused "--session-db and --no-session" run --session-db "$work/run.db" --no-session
refused "--duration and --speed" plan --path sinusoid --duration 3 --speed 0.1

# Nothing moved: no pose reached the peer (it exits on its first one), nothing was written.
if [ -n "$peer_pid" ]; then
  if kill -0 "$peer_pid" 2>/dev/null; then
    kill "$peer_pid"; wait "$peer_pid" 2>/dev/null
  else
    fail "the DDS peer ended during the refused runs: $(cat "$work/peer.out")"
  fi
  grep -q "received [1-9]" "$work/peer.out" && fail "a refused run sent poses: $(cat "$work/peer.out")"
else
  echo "DDS peer not built: the no-pose check is skipped"
fi
for f in default-sessions.db run.db run.log eval.db report.db sessions.db fit.csv plan.csv recording completion.bash; do
  [ -e "$work/$f" ] && fail "a refused command created $f"
done

# The peer does see a run that was not refused (so its silence above means something).
if [ -n "$peer_pid" ]; then
  "$peer" --domain "$domain" --count 1 --start-timeout 60 >"$work/peer2.out" 2>&1 &
  peer_pid=$!
  # Its exit code is not the point (the peer leaves after one pose, so the arm is lost).
  "$BATH_CLI" run --arm dds --domain "$domain" --duration 3 --no-session >"$work/run_ok.out" 2>&1
  wait "$peer_pid" || fail "the peer did not receive the accepted run's poses: $(cat "$work/peer2.out")"
fi

# --help: exit 0, a usage line and an Options section (help2man), and exactly the table's options.
for c in $commands; do
  help=$("$BATH_CLI" "$c" --help) || fail "$c --help exited non-zero"
  [[ "$(head -1 <<<"$help")" == "Usage: bathassist-cli $c "* ]] || fail "$c --help: first line is not the usage"
  grep -q '^Options:$' <<<"$help" || fail "$c --help has no Options: section"
  shown=$(awk '/^Options:$/ { on = 1; next } /^[^ ]/ { on = 0 } on && /^  -/ { sub(/^  (-h,)?/, ""); print $1 }' <<<"$help" | sort)
  want=$( (echo --help; awk -F'\t' -v c="$c" '$1 == c && $2 ~ /^--/ { print $2 }' <<<"$rows") | sort)
  [ "$shown" = "$want" ] || fail "$c --help lists [$(echo $shown)], the table has [$(echo $want)]"
  diff -q <("$BATH_CLI" "$c" -h) <("$BATH_CLI" "$c" --help) >/dev/null || fail "$c -h differs from --help"
done

# Bash completion: the build's file is the generator's output; it offers each command's options.
script="$work/completion-now.bash"
"$BATH_CLI" completion bash --out "$script" || fail "completion bash --out failed"
built="$(dirname "$BATH_CLI")/bathassist-cli.bash"
if [ -f "$built" ]; then cmp -s "$script" "$built" || fail "$built is stale: not what completion bash prints"; fi
complete_words() {  # complete_words LINE: the completions bash would offer at the end of LINE
  bash -c 'source "$1"; COMP_LINE=$2; COMP_POINT=${#2}; _bathassist_cli; printf "%s\n" "${COMPREPLY[@]}"' _ "$script" "$1" | sort
}
[ "$(complete_words "bathassist-cli r" | tr '\n' ' ')" = "record report run " ] || fail "command completion: $(complete_words "bathassist-cli r")"
for c in $commands; do
  want=$( (echo --help; awk -F'\t' -v c="$c" '$1 == c && $2 ~ /^--/ { print $2 }' <<<"$rows") | sort)
  got=$(complete_words "bathassist-cli $c --")
  [ "$got" = "$want" ] || fail "completion of '$c --' offers [$(echo $got)], the table has [$(echo $want)]"
done
[ "$(complete_words "bathassist-cli run --mapper " | tr '\n' ' ')" = "fitter window-pca " ] || fail "run --mapper completion"
[ "$(complete_words "bathassist-cli fit --camera sim:box-" | tr '\n' ' ')" = "box-moving box-static " ] \
  || fail "camera completion after a colon: $(complete_words "bathassist-cli fit --camera sim:box-")"
[ "$(complete_words "bathassist-cli eval --experiment=st")" = "static-box" ] || fail "completion after --option="
[ -z "$(complete_words "bathassist-cli run --duration ")" ] || fail "a number completes to words"
[ "$(complete_words "bathassist-cli completion ")" = "$(printf 'bash\ntable')" ] || fail "completion's FORMAT"

echo "options.sh: $cases refusals checked"
[ "$failures" -eq 0 ] && echo "cli options: all checks passed"
exit "$failures"

# What the command-line tests share (sourced): fail, is_png and expect_error.
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# is_png FILE: whether FILE starts with the PNG signature.
is_png() { [ "$(head -c 4 "$1" | tail -c 3)" = "PNG" ]; }

# expect_error "what" "expected text" command...: exit 1, one stderr line "PROGRAM: error: ..."
# containing the text, and no out.vti / summary.json / out.csv left behind.
expect_error() {
  local what="$1" expected="$2"
  shift 2
  local program
  program="$(basename "$1")"
  rm -f out.vti summary.json out.csv
  "$@" >stdout.txt 2>stderr.txt
  local status=$?
  [ "$status" -eq 1 ] || fail "$what: exit status $status, expected 1"
  [ "$(wc -l <stderr.txt)" -eq 1 ] || fail "$what: stderr has $(wc -l <stderr.txt) lines: $(cat stderr.txt)"
  grep -qF "$program: error: " stderr.txt || fail "$what: no error line: $(cat stderr.txt)"
  grep -qF -- "$expected" stderr.txt || fail "$what: '$expected' not in: $(cat stderr.txt)"
  [ ! -e out.vti ] && [ ! -e out.vti.partial ] || fail "$what: left an output file"
  [ ! -e summary.json ] || fail "$what: left a summary"
  [ ! -e out.csv ] && [ ! -e out.csv.partial ] || fail "$what: left a table"
}

# finish: the verdict, and the exit status.
finish() {
  if [ "$failures" -ne 0 ]; then
    echo "$failures failure(s)"
    exit 1
  fi
  echo "all $1 checks passed"
}

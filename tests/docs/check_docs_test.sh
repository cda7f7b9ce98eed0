#!/usr/bin/env bash
# tools/check-docs on a made-up source tree: a failing command, a missing `# writes:` file and an
# unmarked shell block each fail it, named by document and line; a good tree passes.
# Usage: check_docs_test.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
src=$1 build=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/bad" "$tmp/good"
printf '# bad\n\n```sh runnable\nfalse\n```\n\n```sh runnable\ntrue\n# writes: runs/nothing.txt\n```\n\n```bash\necho unmarked\n```\n' > "$tmp/bad/README.md"
printf '# good\n\n```sh runnable\nmkdir -p runs && echo x > runs/a.txt\n# writes: runs/a.txt\n```\n\n```sh not-runnable\nfalse\n```\n' > "$tmp/good/README.md"
fail=0
out=$(python3 "$src/tools/check-docs" --source "$tmp/bad" --build "$build" --work "$tmp/bad_work" 2>&1)
rc=$?
[ $rc -eq 1 ] || { echo "bad docs: exit $rc, expected 1"; fail=1; }
for want in 'README.md:4: `false` exited with status 1' 'README.md:9: `runs/nothing.txt` is missing' \
            'README.md:12: a ```bash block must be marked `runnable` or `not-runnable`'; do
  grep -qF -- "$want" <<< "$out" || { echo "bad docs: no '$want' in:"; echo "$out"; fail=1; }
done
out=$(python3 "$src/tools/check-docs" --source "$tmp/good" --build "$build" --work "$tmp/good_work" 2>&1)
rc=$?
[ $rc -eq 0 ] || { echo "good docs: exit $rc, expected 0:"; echo "$out"; fail=1; }
[ $fail -eq 0 ] && echo "check-docs fails bad docs and passes good ones"
exit $fail

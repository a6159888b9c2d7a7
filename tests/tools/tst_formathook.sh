#!/usr/bin/env bash
# scripts/hooks/pre-commit in a scratch repository with the project's .clang-format: a staged line
# laid out against the style is refused and named, a staged line in the style passes, and lines the
# commit does not touch are never judged.
set -euo pipefail
root="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
git init -q
git config user.email test@example.invalid
git config user.name test
cp "$root/.clang-format" .
# An old line against the style: the hook must leave it alone.
printf 'int old( ){return 0;}\n' > a.cpp
git add . && git commit -q --no-verify -m base

printf 'int old( ){return 0;}\nint g()\n{\n    return 2;\n}\n' > a.cpp
git add a.cpp
"$root/scripts/hooks/pre-commit" || { echo "FAIL: a staged line in the style was refused"; exit 1; }

printf 'int old( ){return 0;}\nint   h( ){return 3;}\n' > a.cpp
git add a.cpp
if out="$("$root/scripts/hooks/pre-commit" 2>&1)"; then
    echo "FAIL: a staged line against the style passed"; exit 1
fi
grep -q 'int   h( ){return 3;}' <<<"$out" || { echo "FAIL: the refusal does not show the line: $out"; exit 1; }
if grep -q '^[-+]int old' <<<"$out"; then echo "FAIL: an unchanged line was judged: $out"; exit 1; fi
echo "PASS"

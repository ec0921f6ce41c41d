#!/usr/bin/env bash
# Unpack a pinned MathJax 3 into _vendor/html/book/_mathjax/ so the built book typesets
# math offline (see book/_ext/offline_book.py). Only the files the pages use are kept:
# es5/tex-mml-chtml.js, its CHTML fonts and the TeX extensions it may autoload (~4 MB).
# Without npm, nothing is fetched and the book falls back to the CDN (the build says so).
set -euo pipefail
cd "$(dirname "$0")/../.."
version="${1:-3.2.2}"  # the pinned MathJax 3 release
dest="_vendor/html/book/_mathjax"
stamp="$dest/.version"
if [ -f "$dest/tex-mml-chtml.js" ] && [ "$(cat "$stamp" 2>/dev/null)" = "$version" ]; then
    exit 0
fi
if ! command -v npm >/dev/null 2>&1; then
    echo "fetch_mathjax: npm not found; the book will load MathJax from the CDN (math needs a network)." >&2
    exit 0
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
echo "fetch_mathjax: npm pack mathjax@$version"
if ! (cd "$tmp" && npm pack --silent "mathjax@$version" >/dev/null); then
    echo "fetch_mathjax: npm pack failed; the book will load MathJax from the CDN (math needs a network)." >&2
    exit 0
fi
tar -xzf "$tmp"/mathjax-"$version".tgz -C "$tmp" \
    package/es5/tex-mml-chtml.js package/es5/output/chtml/fonts package/es5/input/tex/extensions
rm -rf "$dest"
mkdir -p "$dest"
cp -R "$tmp"/package/es5/. "$dest"/
echo "$version" > "$stamp"
echo "fetch_mathjax: MathJax $version in $dest ($(du -sh "$dest" | cut -f1))"

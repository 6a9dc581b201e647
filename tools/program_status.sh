#!/bin/sh
# program_status.sh GLIM [CORPUS]
#
# Runs glim on every C program of the public-program corpus and prints, as
# markdown on standard output, the table of tests/programs/STATUS.md: per
# program whether it runs today, and if not the first error glim reports and
# its cause in a few words.
#
#   GLIM    the glim binary to try (e.g. build/cli/glim)
#   CORPUS  the corpus folder, laid out as <source>/<file>.c (default: the
#           tests/programs folder beside this script's tools/ folder)
#
# Each program is first checked (glim check); one that passes is rendered
# (glim render, first frame, to a temporary PNG), since some errors appear
# only when the program runs. A program "runs" when both succeed. The cause
# is derived from the first error message by the patterns in cause() below;
# an unknown message is shown as it is.
#
# Usage: tools/program_status.sh build/cli/glim > tests/programs/STATUS.md
# Environment: GLIM_STATUS_TIMEOUT, seconds allowed per glim run (default 120;
# used only where timeout(1) exists).

set -u

if [ $# -lt 1 ] || [ $# -gt 2 ]; then
    echo "usage: $0 GLIM [CORPUS]" >&2
    exit 2
fi

glim=$1
case $glim in
    /*) ;;
    *) glim=$(pwd)/$glim ;;
esac
if [ ! -x "$glim" ]; then
    echo "$0: $glim is not an executable" >&2
    exit 2
fi

here=$(cd "$(dirname "$0")" && pwd)
corpus=${2:-$here/../tests/programs}
if [ ! -d "$corpus" ]; then
    echo "$0: no corpus folder $corpus" >&2
    exit 2
fi
corpus=$(cd "$corpus" && pwd)

limit=${GLIM_STATUS_TIMEOUT:-120}
if command -v timeout >/dev/null 2>&1; then
    run_limited() { timeout "$limit" "$@"; }
else
    run_limited() { "$@"; }
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/program_status.XXXXXX") || exit 2
trap 'rm -rf "$work"' EXIT HUP INT TERM

# cause MESSAGE FILE: a few words naming what stops the program
cause() {
    msg=$1
    file=$2
    case $msg in
        *"'switch' statements"*) echo "switch statement" ;;
        *"preprocessor conditionals ("*)
            d=${msg#*preprocessor conditionals (}
            echo "${d%%)*}" ;;
        *"preprocessor directives are only supported at file scope"*)
            echo "#directive inside a function" ;;
        *"function-like macros"*) echo "function-like macro" ;;
        *"'typedef'"*) echo "typedef" ;;
        *"structures and unions"*) echo "struct" ;;
        *"arrays of more than 2 dimensions"*) echo "3-D array" ;;
        *"arrays of pointers"*) echo "array of pointers" ;;
        *"subscripted value of type 'char **'"*) echo "argv[0] (char **)" ;;
        *"pointer arithmetic"*) echo "pointer arithmetic" ;;
        *"casts to pointer types"*) echo "pointer cast" ;;
        *"passing"*"'char *'"*) echo "char * argument" ;;
        *"use of undeclared identifier '"*)
            id=${msg#*use of undeclared identifier \'}
            id=${id%%\'*}
            case $id in
                glut*|GLUT_*) echo "GLUT: $id" ;;
                glu*|GLU_*) echo "GLU: $id" ;;
                GL_*_EXT|GL_*_ARB|gl*EXT|gl*ARB) echo "GL extension: $id" ;;
                gl*|GL_*) echo "GL: $id" ;;
                *) echo "undeclared $id" ;;
            esac ;;
        *"expected "*) echo "parse error" ;;
        timeout*) echo "timeout" ;;
        signal*) echo "crash ($msg)" ;;
        *) echo "$msg" | cut -c 1-60 ;;
    esac
}

# first_error OUTPUT_FILE: the first error line, or the first line
first_error() {
    line=$(grep 'error:' "$1" | head -n 1)
    [ -n "$line" ] || line=$(grep . "$1" | head -n 1)
    echo "$line"
}

# other_causes OUTPUT_FILE FILE FIRST: the causes of the further errors glim
# reported in the same run, each once, FIRST left out (glim goes on after
# some errors, such as an unknown name, and stops at a parse error)
other_causes() {
    grep 'error:' "$1" | sed -n '2,$p' | sed 's/^.*error: //' |
        while IFS= read -r m; do cause "$m" "$2"; done |
        awk -v first="$3" '$0 != first && !seen[$0]++' |
        paste -s -d ';' - | sed 's/;/; /g'
}

# md TEXT: TEXT made safe inside a markdown table cell
md() {
    printf '%s' "$1" | sed -e 's/|/\\|/g' -e 's/`/'"'"'/g'
}

results=$work/results
: > "$results"
total=0
running=0
cd "$corpus" || exit 2
for prog in $(find . -name '*.c' | sed 's|^\./||' | LC_ALL=C sort); do
    total=$((total + 1))
    out=$work/out
    stage=check
    run_limited "$glim" check "$prog" > "$out" 2>&1
    rc=$?
    if [ $rc -eq 0 ]; then
        stage=render
        run_limited "$glim" render "$prog" -o "$work/frame.png" > "$out" 2>&1
        rc=$?
    fi
    if [ $rc -eq 0 ]; then
        running=$((running + 1))
        printf '%s\truns\n' "$prog" >> "$results"
        continue
    fi
    if [ $rc -eq 124 ]; then
        msg="timeout after ${limit} s in glim $stage"
        where=""
        c=$(cause "timeout" "$prog")
    elif [ $rc -gt 128 ]; then
        msg="signal $((rc - 128)) in glim $stage"
        where=""
        c=$(cause "$msg" "$prog")
    else
        line=$(first_error "$out")
        # "FILE:LINE:COL: error: MESSAGE"
        case $line in
            "$prog":*) rest=${line#"$prog":}
                       where=${rest%%: *}
                       msg=${rest#*: } ;;
            *) where=""; msg=$line ;;
        esac
        msg=${msg#error: }
        c=$(cause "$msg" "$prog")
    fi
    others=$(other_causes "$out" "$prog" "$c")
    printf '%s\tfails (%s)\t%s\t%s\t%s\n' "$prog" "$stage" "$c" \
        "${where:+$where: }$msg" "${others:--}" >> "$results"
done

echo "# Corpus programs under glim today"
echo
echo "$running of $total run today."
echo
version=$("$glim" --version 2>/dev/null | head -n 1)
echo "Generated by \`tools/program_status.sh GLIM\` (${version:-$(basename "$glim")}). \"Runs\" means"
echo "\`glim check\` and \`glim render\` (first frame) both succeed; it does not yet"
echo "mean that the image matches the real program on Mesa. For the others the"
echo "first error glim reports, and its cause."
echo
echo "## First-failure causes"
echo
echo "| cause | programs |"
echo "| --- | ---: |"
awk -F '\t' '$2 != "runs" { n[$3]++ } END { for (c in n) printf "%d\t%s\n", n[c], c }' "$results" |
    LC_ALL=C sort -t "$(printf '\t')" -k1,1nr -k2,2 |
    while IFS="$(printf '\t')" read -r n c; do
        echo "| $(md "$c") | $n |"
    done
echo
echo "\"Further causes\" are the other errors glim"
echo "reported in the same run; glim stops at the first parse error, so"
echo "they are a lower bound."
echo
echo "## Per program"
echo
echo "| program | outcome | cause | first error | further causes reported |"
echo "| --- | --- | --- | --- | --- |"
while IFS="$(printf '\t')" read -r prog outcome c msg others; do
    echo "| $prog | $outcome | $(md "$c") | $(md "$msg") | $(md "$others") |"
done < "$results"

#!/usr/bin/env bash
# The installation checked end to end, one ctest test per CHECK (registered by
# cmake/Install.cmake):
#   install_test.sh CHECK CONFIG
# CONFIG is the shell file cmake/Install.cmake writes (source and build directories, scratch
# directory, version, install directories). `prefix` installs into a scratch prefix and runs
# the installed binary; the other checks read that prefix. A check whose tool is missing
# exits 77, which ctest reports as skipped.
set -euo pipefail

check=$1
# shellcheck source=/dev/null
. "$2"
prefix=$work_dir/prefix

fail() {
    echo "FAIL: $*" >&2
    exit 1
}
skip() {
    echo "SKIPPED: $*"
    exit 77
}
need_prefix() {
    [ -x "$prefix/$bindir/glim" ] || fail "nothing installed in $prefix (run the test install.prefix)"
}

check_prefix() {
    rm -rf "$work_dir"
    mkdir -p "$work_dir/run"
    "$cmake" --install "$build_dir" --prefix "$prefix" >"$work_dir/install.log" 2>&1 ||
        { cat "$work_dir/install.log"; fail "cmake --install failed"; }

    local f
    for f in "$bindir/glim" "$mandir/man1/glim.1" "$bash_completiondir/glim" "$zsh_completiondir/_glim" \
        "$docdir/README.md" "$docdir/docs/language.md" "$docdir/docs/gallery.md" \
        "$docdir/docs/images/lecture_sphere.png" "$docdir/grammar/GRAMMAR.md" \
        "$docdir/examples/lecture/lecture_sphere.glim" "$docdir/examples/gltf/cube.gltf"; do
        [ -f "$prefix/$f" ] || fail "$f is not installed"
    done
    # Only glim's own files, nothing else: no tests, benches, libraries or headers.
    local unexpected
    unexpected=$(cd "$prefix" && find . -type f | sed 's|^\./||' | grep -v -x -F \
        -e "$bindir/glim" -e "$mandir/man1/glim.1" -e "$bash_completiondir/glim" \
        -e "$zsh_completiondir/_glim" | grep -v "^$docdir/" || true)
    [ -z "$unexpected" ] || fail "installed but not glim's: $unexpected"
    [ "$(ls "$prefix/$bindir")" = glim ] || fail "$bindir holds more than glim: $(ls "$prefix/$bindir")"
    if command -v readelf >/dev/null; then
        ! readelf -d "$prefix/$bindir/glim" | grep -E 'RPATH|RUNPATH' ||
            fail "the installed binary keeps a run path into the build tree"
    else
        echo "note: readelf not found, the run path was not checked"
    fi

    # The installed binary, away from the source and build trees, on an installed example.
    local glim=$prefix/$bindir/glim
    cd "$work_dir/run"
    "$glim" --version >version.txt
    head -n 1 version.txt | grep -E -q "^glim $version( \(git [^)]+\))?$" ||
        fail "glim --version says '$(head -n 1 version.txt)', expected glim $version"
    grep -q "Boost" version.txt && grep -q "GLM" version.txt && grep -q "tinygltf" version.txt ||
        fail "glim --version does not list the libraries: $(cat version.txt)"
    "$glim" render "$prefix/$docdir/examples/lecture/lecture_sphere.glim" -o sphere.png
    [ -s sphere.png ] || fail "glim render wrote no image"
    [ "$(head -c 8 sphere.png | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] ||
        fail "sphere.png is not a PNG"
    grep -q "glim $version" "$prefix/$mandir/man1/glim.1" || fail "the man page does not carry the version $version"
    echo "installed into $prefix and rendered $(wc -c <sphere.png) bytes of PNG with the installed glim"
}

check_man_lint() {
    need_prefix
    local man=$prefix/$mandir/man1/glim.1 linted="" out
    if command -v groff >/dev/null; then
        for device in ps utf8; do
            out=$(groff -ww -z -man -T"$device" "$man" 2>&1) || fail "groff -T$device failed: $out"
            [ -z "$out" ] || fail "groff -ww -z -man -T$device warns: $out"
        done
        linted="$linted groff"
    fi
    if command -v mandoc >/dev/null; then
        out=$(mandoc -T lint -W all "$man" 2>&1) || fail "mandoc -T lint: $out"
        linted="$linted mandoc"
    fi
    [ -n "$linted" ] || skip "neither groff (groff-base) nor mandoc is installed"
    echo "glim.1 is clean for:$linted"
}

# Option and subcommand names in a text: -o, --size, ... (but not OUT-ambient or Ctrl-C).
option_names() {
    grep -o -E '(^|[^[:alnum:]_-])--?[a-z][a-z-]*' | sed -E 's/^[^-]+//' | sort -u
}

# The tags of the man page's .TP items in section $2 of file $1, in plain text.
man_tags() {
    awk -v want="$2" '
        /^\.SH/ { section = $0; sub(/^\.SH +/, "", section); gsub(/"/, "", section); next }
        /^\.TP/ { tag = 1; next }
        /^\.\\"/ { next }
        tag { tag = 0; if (section == want) print }
    ' "$1" | sed -E 's/^\.[A-Z]+ +//; s/\\f[BIRP]//g; s/\\-/-/g; s/"//g'
}

check_man_matches_help() {
    need_prefix
    local man=$prefix/$mandir/man1/glim.1 help
    help=$("$prefix/$bindir/glim" --help)
    local help_options man_options help_commands man_commands
    help_options=$(option_names <<<"$help")
    man_options=$(man_tags "$man" OPTIONS | option_names)
    help_commands=$(grep -o -E '^(usage:)?[[:space:]]*glim [a-z]+' <<<"$help" | awk '{print $NF}' | sort -u)
    man_commands=$(man_tags "$man" COMMANDS | cut -d' ' -f1 | sort -u)
    local status=0
    [ -n "$help_options" ] && [ -n "$help_commands" ] || fail "found no options or subcommands in glim --help"
    if [ "$help_options" != "$man_options" ]; then
        echo "options of glim --help without an item in glim(1):" $(comm -23 <(echo "$help_options") <(echo "$man_options"))
        echo "options with an item in glim(1) that glim --help lacks:" $(comm -13 <(echo "$help_options") <(echo "$man_options"))
        status=1
    fi
    if [ "$help_commands" != "$man_commands" ]; then
        echo "subcommands of glim --help:" $help_commands
        echo "subcommands in glim(1)'s COMMANDS:" $man_commands
        status=1
    fi
    local script word
    for script in "$prefix/$bash_completiondir/glim" "$prefix/$zsh_completiondir/_glim"; do
        for word in $help_options $help_commands; do
            grep -q -F -e "$word" "$script" || { echo "$script does not complete $word"; status=1; }
        done
    done
    [ $status = 0 ] || fail "glim --help, glim(1) and the completions disagree"
    echo "glim --help, glim(1) and both completions agree on:" $help_commands $help_options
}

# Runs the bash completion for each "line|expected completions" of standard input, with
# bash-completion's bash_completion sourced first if $1 names it.
run_bash_cases() {
    local library=$1 cases
    cases=$(cat)
    mkdir -p "$work_dir/complete" && cd "$work_dir/complete"
    mkdir -p sub && touch a.glim b.c c.cpp d.png e.txt model.gltf model.glb
    XDG_DATA_DIRS=$prefix/share bash --norc --noprofile -c '
        library=$1 script=$2 cases=$3
        if [ -n "$library" ]; then
            . "$library"
            # bash-completion loads the installed file on first use, from XDG_DATA_DIRS.
            _completion_loader glim
            complete -p glim | grep -q -- "-F _glim" || { echo "bash-completion did not load $script"; exit 1; }
        else
            . "$script"
        fi
        status=0
        while IFS="|" read -r line expected; do
            [ -n "$line" ] || continue
            COMP_LINE=$line COMP_POINT=${#line}
            # As readline splits: at blanks, and "=" (in COMP_WORDBREAKS) is a word of its own.
            read -ra COMP_WORDS <<<"${line//=/ = }"
            [[ $line == *" " ]] && COMP_WORDS+=("")
            COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
            COMPREPLY=()
            _glim glim "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD - 1]}"
            got=$(printf "%s\n" "${COMPREPLY[@]}" | sed "/^$/d" | sort | tr "\n" " " | sed "s/ $//")
            if [ "$got" != "$expected" ]; then
                echo "\"$line<TAB>\" offers \"$got\", expected \"$expected\""
                status=1
            fi
        done <<<"$cases"
        exit $status
    ' bash "$library" "$prefix/$bash_completiondir/glim" "$cases" || fail "bash completion${library:+ with $library}"
}

bash_cases() {
    cat <<'EOF'
glim |--help --version check diff explain export render
glim re|render
glim render --sh|--shading
glim render --shading |flat gouraud phong smooth
glim render --shading=p|phong
glim render --gl-errors |stop warn
glim render --terms ambient,d|ambient,diffuse
glim render --terms ambient,|ambient,diffuse ambient,emission ambient,specular
glim render --compare flat,s|flat,smooth
glim render --wireframe=|all depth
glim render --wi|--wireframe --wireframe=
glim render |a.glim b.c c.cpp sub
glim render --size 64x64 |a.glim b.c c.cpp sub
glim render --size=64x64 |a.glim b.c c.cpp sub
glim render -o |d.png sub
glim render a.glim --st|--stats
glim export a.glim -o |model.glb model.gltf sub
glim check --|--gl-errors --max-steps
glim explain a.glim |
glim explain a.glim 10 20 --y|--y-down
glim explain a.glim 10 20 --dr|--draw
glim explain a.glim 10 20 --draw |d.png sub
glim render a.glim --la|--labels
glim diff |a.glim b.c c.cpp sub
glim diff a.glim |a.glim b.c c.cpp sub
glim diff a.glim b.c --to|--tolerance
glim diff a.glim b.c --max-s|--max-share --max-steps
glim diff a.glim b.c -o |d.png sub
EOF
}

check_bash_completion() {
    need_prefix
    command -v bash >/dev/null || skip "bash is not installed"
    bash -n "$prefix/$bash_completiondir/glim" || fail "bash -n: syntax error in the bash completion"
    bash_cases | run_bash_cases ""
    echo "bash completion: bash -n clean, $(bash_cases | wc -l) completions right without bash-completion"
}

check_bash_completion_package() {
    need_prefix
    local library=/usr/share/bash-completion/bash_completion
    [ -f "$library" ] || skip "bash-completion is not installed ($library)"
    bash_cases | run_bash_cases "$library"
    echo "bash completion: loaded by bash-completion from $bash_completiondir, $(bash_cases | wc -l) completions right"
}

check_zsh_completion() {
    need_prefix
    command -v zsh >/dev/null || skip "zsh is not installed"
    local script=$prefix/$zsh_completiondir/_glim
    zsh -n "$script" || fail "zsh -n: syntax error in the zsh completion"
    # compinit reads the #compdef line of every function on the fpath.
    local bound
    bound=$(zsh -f -c 'fpath=("$1" $fpath); autoload -Uz compinit; compinit -u -d "$2"; print -r -- "${_comps[glim]-}"' \
        zsh "$(dirname "$script")" "$work_dir/zcompdump")
    [ "$bound" = _glim ] || fail "compinit does not bind _glim to glim (got '$bound')"
    echo "zsh completion: zsh -n clean, compinit binds _glim to glim"
}

check_deb() {
    local tool
    # CPack's DEB generator runs dpkg-shlibdeps (dpkg-dev) on what file(1) says is an ELF file.
    for tool in "$cpack" dpkg-deb dpkg-shlibdeps file; do
        command -v "$tool" >/dev/null || skip "$tool is not installed (packages dpkg-dev and file)"
    done
    local out=$deb_dir
    rm -rf "$out"
    mkdir -p "$out"
    "$cpack" -G DEB --config "$build_dir/CPackConfig.cmake" -B "$out" >"$out/cpack.log" 2>&1 ||
        { cat "$out/cpack.log"; fail "cpack -G DEB failed"; }
    local deb
    deb=$(ls "$out"/glim_"$version"_*.deb) || fail "cpack made no glim_${version}_*.deb"
    local info
    info=$(dpkg-deb -I "$deb")
    grep -q -x " Package: glim" <<<"$info" || fail "Package field: $info"
    grep -q -x " Version: $version" <<<"$info" || fail "Version field: $info"
    grep -q -x " Section: graphics" <<<"$info" || fail "Section field: $info"
    grep -q "^ Maintainer: .*<.*@.*>" <<<"$info" || fail "Maintainer field: $info"
    local depends
    depends=$(grep "^ Depends:" <<<"$info") || fail "no Depends field: $info"
    local names
    names=$(sed -E 's/^ Depends://; s/\([^)]*\)//g; s/[|,]/\n/g' <<<"$depends" | tr -d ' ' | sed '/^$/d')
    for p in libc6 libstdc++6 libgcc-s1; do
        grep -q -x -F "$p" <<<"$names" || fail "Depends lacks $p: $depends"
    done
    ! grep -q -e '-dev$' <<<"$names" || fail "Depends names a -dev package: $depends"
    local contents
    contents=$(dpkg-deb -c "$deb" | awk '{print $6}')
    for f in ./usr/bin/glim ./usr/share/man/man1/glim.1 ./usr/share/bash-completion/completions/glim \
        ./usr/share/zsh/vendor-completions/_glim ./usr/share/doc/glim/README.md \
        ./usr/share/doc/glim/examples/lecture/lecture_sphere.glim; do
        grep -q -x -F "$f" <<<"$contents" || fail "$deb lacks $f"
    done
    echo "$(basename "$deb"):$depends"
}

case $check in
    prefix | man_lint | man_matches_help | bash_completion | bash_completion_package | zsh_completion | deb)
        "check_$check" ;;
    *) fail "unknown check '$check'" ;;
esac

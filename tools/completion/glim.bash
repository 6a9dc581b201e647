# bash completion for glim(1), the OpenGL 1.x scene-script renderer.    -*- shell-script -*-
# Installed as share/bash-completion/completions/glim, where bash-completion loads it on first
# use; it also works sourced on its own, without the bash-completion package.
# The subcommands, options and values are those of cli/options.cpp and cli/teach_options.cpp.

# Completes file names with one of the |-separated extensions $1, and directories.
_glim_filedir()
{
    if declare -F _filedir >/dev/null; then
        _filedir "$1"
        return
    fi
    local -a extensions files
    local f ext
    IFS='|' read -ra extensions <<<"$1"
    local IFS=$'\n'
    files=($(compgen -f -- "$cur"))
    compopt -o filenames 2>/dev/null
    for f in "${files[@]}"; do
        if [[ -d $f ]]; then
            COMPREPLY+=("$f")
            continue
        fi
        for ext in "${extensions[@]}"; do
            if [[ $f == *."$ext" ]]; then
                COMPREPLY+=("$f")
                break
            fi
        done
    done
}

# Completes the last item of the comma-separated list in $cur from the words $1; with $2 set
# to "unique", items already in the list are not offered again (glim rejects duplicates).
_glim_list()
{
    local prefix="" item
    [[ $cur == *,* ]] && prefix=${cur%,*},
    local -a left=()
    for item in $1; do
        [[ ${2-} == unique && ,$prefix == *,"$item",* ]] && continue
        left+=("$item")
    done
    COMPREPLY=($(compgen -P "$prefix" -W "${left[*]}" -- "${cur##*,}"))
    compopt -o nospace 2>/dev/null
}

# Prints how many positional arguments (the scene, then explain's X and Y or diff's second
# scene) come before the word being completed.
_glim_positionals()
{
    local i n=0
    for ((i = 2; i < cword; i++)); do
        case ${words[i]} in
            -o | --output | --size | --shading | --threads | --repeat | --gl-errors | --max-steps | --terms | --compare | \
                --normal-length | --labels | --draw | --vector-length | --tolerance | --max-share)
                # Its value follows, as the next word or (without bash-completion) after a "=" word.
                if [[ ${words[i + 1]-} == = ]]; then ((i += 2)); else ((i++)); fi
                ;;
            =) ((i++)) ;;
            -?*) ;;
            *) ((n++)) ;;
        esac
    done
    echo "$n"
}

_glim()
{
    local cur prev words cword split
    if declare -F _init_completion >/dev/null; then
        _init_completion -s || return
    else
        COMPREPLY=()
        words=("${COMP_WORDS[@]}")
        cword=$COMP_CWORD
        cur=${words[cword]}
        prev=${words[cword - 1]-}
        split=false
        # bash splits "--opt=value" into "--opt" "=" "value"; undo that as _init_completion -s does.
        if [[ $cur == = && $prev == --* ]]; then
            cur=""
            split=true
        elif [[ $prev == = && ${words[cword - 2]-} == --* ]]; then
            prev=${words[cword - 2]}
            split=true
        fi
    fi

    local command=${words[1]-}
    if ((cword == 1)); then
        COMPREPLY=($(compgen -W 'render check export explain diff --help --version' -- "$cur"))
        return
    fi

    local options
    case $command in
        render) options='-o --output --size --shading --threads --repeat --stats --terms --compare
                         --wireframe --wireframe= --normals --normals= --normal-length --labels --watch
                         --gl-errors --max-steps' ;;
        check) options='--gl-errors --max-steps' ;;
        export) options='-o --output --size --gl-errors --max-steps' ;;
        explain) options='--size --shading --threads --y-down --draw --vector-length --gl-errors --max-steps' ;;
        diff) options='-o --output --size --shading --threads --tolerance --max-share --gl-errors --max-steps' ;;
        *) return ;;
    esac

    case $prev in
        -o | --output | --draw)
            if [[ $command == export ]]; then _glim_filedir 'gltf|glb'; else _glim_filedir png; fi
            return
            ;;
        --shading)
            COMPREPLY=($(compgen -W 'flat smooth gouraud phong' -- "$cur"))
            return
            ;;
        --gl-errors)
            COMPREPLY=($(compgen -W 'stop warn' -- "$cur"))
            return
            ;;
        --terms)
            _glim_list 'ambient diffuse specular emission' unique
            return
            ;;
        --compare)
            _glim_list 'flat smooth gouraud phong'
            return
            ;;
        --size | --threads | --repeat | --max-steps | --normal-length | --vector-length | --tolerance | --max-share | \
            --labels)
            return # a number, WxH or labels: nothing to offer
            ;;
        --wireframe)
            # Only "--wireframe=VALUE" takes a value: after "--wireframe " comes the next argument.
            if [[ $split == true ]]; then
                COMPREPLY=($(compgen -W 'all depth' -- "$cur"))
                return
            fi
            ;;
        --normals)
            # As --wireframe: only "--normals=VALUE" takes a value.
            if [[ $split == true ]]; then
                COMPREPLY=($(compgen -W 'face vertex both' -- "$cur"))
                return
            fi
            ;;
    esac
    [[ $split == true ]] && return

    local positionals
    positionals=$(_glim_positionals)
    local scenes=1
    [[ $command == diff ]] && scenes=2
    if [[ $cur == -* ]] || { ((positionals >= scenes)) && [[ $command != explain ]]; }; then
        # One scene (two for diff), so after it come options.
        COMPREPLY=($(compgen -W "$options" -- "$cur"))
        [[ ${#COMPREPLY[@]} -eq 1 && ${COMPREPLY[0]} == *= ]] && compopt -o nospace 2>/dev/null
        return
    fi
    # glim explain SCENE X Y: after the scene come the pixel's coordinates.
    [[ $command == explain ]] && ((positionals >= 1)) && return
    _glim_filedir 'glim|c|cpp'
} &&
    complete -F _glim glim

# ex: filetype=sh

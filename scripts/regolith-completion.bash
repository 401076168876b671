# bash completion for regolith: commands, sub-commands and each one's options (read from its
# --help, so it follows the binary). Installed as share/bash-completion/completions/regolith.
_regolith() {
  local cur=${COMP_WORDS[COMP_CWORD]}
  local words=("${COMP_WORDS[@]:1:COMP_CWORD-1}")
  local path=() w
  for w in "${words[@]}"; do [[ $w == -* ]] && break; path+=("$w"); done
  local help
  help=$("${COMP_WORDS[0]}" "${path[@]}" --help 2>/dev/null) || return
  if [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "$(grep -oE -- '--[a-z][a-z0-9-]*' <<<"$help" | sort -u)" -- "$cur"))
  elif grep -q '^Subcommands:' <<<"$help"; then
    COMPREPLY=($(compgen -W "$(sed -n '/^Subcommands:/,$p' <<<"$help" | awk 'NR>1 && /^  [a-z]/ {print $1}')" -- "$cur"))
  else
    COMPREPLY=($(compgen -f -- "$cur"))
  fi
}
complete -o filenames -F _regolith regolith

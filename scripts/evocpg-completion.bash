# bash completion of evocpg: subcommands, options, and a config's key=value overrides. The
# candidates come from the program itself (evocpg complete), so they are always its own.
_evocpg() {
  local line=${COMP_LINE:0:COMP_POINT}
  local -a words
  read -ra words <<<"$line"
  # After a space the word being typed is empty.
  if [[ $line == *[[:space:]] ]]; then words+=(""); fi
  ((${#words[@]} > 1)) || return 0
  local typed=${words[-1]}
  local -a candidates
  mapfile -t candidates < <("${words[0]}" complete -- "${words[@]:1}" 2>/dev/null)
  # bash splits key=value at '=' (COMP_WORDBREAKS): reply with what follows its current word.
  local current=${COMP_WORDS[COMP_CWORD]}
  local before=${typed%"$current"}
  COMPREPLY=()
  local candidate
  for candidate in "${candidates[@]}"; do COMPREPLY+=("${candidate#"$before"}"); done
  if ((${#COMPREPLY[@]} == 1)) && [[ ${COMPREPLY[0]} == *= ]]; then
    compopt -o nospace 2>/dev/null
  fi
  return 0
}
complete -o default -F _evocpg evocpg

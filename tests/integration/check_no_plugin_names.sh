#!/usr/bin/env bash
# Core and the console know plugins and LEDs only as data: no shipped plugin id and no LED id of
# a shipped UUV model appears as a string in core/ or ui/ code (comments are not code). What a
# host needs to know of a plugin is in its metadata; the default pipeline, schedule and models
# are in resources/config/.
#
#   check_no_plugin_names.sh SOURCE_DIR
set -uo pipefail
source_dir=${1:?usage: check_no_plugin_names.sh SOURCE_DIR}
cd "$source_dir" || exit 2

ids() {  # every "id": "..." value of the given JSON files
  grep -ho '"id"[[:space:]]*:[[:space:]]*"[^"]*"' "$@" | sed 's/.*"\([^"]*\)"$/\1/' | sort -u
}
# A plugin id that is also a field name of the model files or of plugin metadata ("colour":
# the colour identifier, an LED's colour, a hint) is a word of those formats there, not the
# plugin: core may read and write its own formats.
keys() {  # every key of the given JSON files
  grep -ho '"[A-Za-z_][A-Za-z0-9_]*"[[:space:]]*:' "$@" | sed 's/^"\([^"]*\)".*/\1/' | sort -u
}
mapfile -t plugin_ids < <(ids plugins/*/*/metadata.json |
  grep -v -x -F -f <(keys resources/models/*.json plugins/*/*/metadata.json))
mapfile -t led_ids < <(ids resources/models/*.json | grep -v -x -F -f <(printf '%s\n' "${plugin_ids[@]}"))
if [ "${#plugin_ids[@]}" -lt 5 ] || [ "${#led_ids[@]}" -lt 1 ]; then
  echo "check_no_plugin_names: found ${#plugin_ids[@]} plugin ids and ${#led_ids[@]} LED ids; expected more" >&2
  exit 2
fi

# A name counts when a string literal is the name, or starts with it followed by '.' (a
# schedule key such as "threshold.percentile").
pattern=""
for id in "${plugin_ids[@]}" "${led_ids[@]}"; do
  quoted=$(printf '%s' "$id" | sed 's/[.[\*^$-]/\\&/g')
  pattern+="${pattern:+|}\"${quoted}[\".]|'${quoted}'"
done

status=0
while IFS= read -r -d '' file; do
  hits=$(sed 's://.*$::' "$file" | grep -nE "$pattern")
  if [ -n "$hits" ]; then
    printf '%s\n' "$hits" | sed "s|^|$file:|"
    status=1
  fi
done < <(find core ui -type f \( -name '*.cpp' -o -name '*.hpp' \) -print0)

if [ "$status" -eq 0 ]; then
  echo "check_no_plugin_names: core/ and ui/ name none of ${#plugin_ids[@]} plugin ids and ${#led_ids[@]} LED ids"
else
  echo "check_no_plugin_names: the lines above name a plugin or LED; move that knowledge into metadata or resources/config/" >&2
fi
exit "$status"

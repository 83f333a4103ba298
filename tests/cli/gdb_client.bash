# A raw GDB remote protocol client in bash (/dev/tcp on fd 3), sourced by the tests that misbehave as
# gdb-multiarch never would. Needs: work, fail (gdb_lib.sh).
# pkt PAYLOAD: the packet with its checksum.
pkt() {
    local p=$1 s=0 i c
    for ((i = 0; i < ${#p}; i++)); do
        printf -v c '%d' "'${p:i:1}"
        s=$(((s + c) % 256))
    done
    printf '$%s#%02x' "$p" "$s"
}
# reply: the next reply from the server, acks included ("+", "-", or "$payload#cs"), 5 s at most.
reply() {
    local ch r=""
    IFS= read -r -t 5 -N 1 ch <&3 || { echo "<timeout>"; return; }
    if [ "$ch" != '$' ]; then echo "$ch"; return; fi
    r='$'
    while IFS= read -r -t 5 -N 1 ch <&3; do
        r+=$ch
        if [ "$ch" = '#' ]; then
            IFS= read -r -t 5 -N 2 ch <&3
            r+=$ch
            break
        fi
    done
    echo "$r"
}
client_log=$work/client.txt
send() { printf '%s' "$1" >&3; echo ">> ${1:0:60}" >>"$client_log"; }
want() { # want WHAT EXPECTED: the next reply is EXPECTED (a glob)
    local r
    r=$(reply)
    echo "<< ${r:0:80}" >>"$client_log"
    # shellcheck disable=SC2053
    [[ "$r" == $2 ]] || fail "$1: got '${r:0:80}', expected '$2'"
}


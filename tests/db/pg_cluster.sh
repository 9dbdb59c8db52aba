#!/usr/bin/env bash
# A throw-away PostgreSQL cluster for the archive tests, from Debian's
# postgresql package: pg_cluster.sh start DIR [PASSWORD],
# pg_cluster.sh stop DIR [fast|immediate] | restart DIR (after a stop).
# start: initdb in DIR (wiped first) and a server listening only on a Unix
# socket in DIR, with trust authentication for the database user "rinscal"
# (with PASSWORD: SCRAM authentication, that password);
# prints the server's URL (database "postgres"). As root, the server runs as
# the unprivileged user postgres (initdb refuses root). A missing server is an
# error, never a skip. The server runs with fsync off (the tests need no
# durability) unless RINSCAL_PG_FSYNC=on (rinscal-bench archive: commits as
# an archive server makes them).
set -euo pipefail
action=${1:?start or stop}
dir=${2:?cluster folder}
port=5433
bindir=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -1 || true)
if [ -z "$bindir" ] || [ ! -x "$bindir/initdb" ]; then
  echo "pg_cluster.sh: no PostgreSQL server (initdb) under /usr/lib/postgresql; scripts/setup.sh installs it" >&2
  exit 1
fi
server_start() {
  as_server "$bindir/pg_ctl" -D "$dir/data" -l "$dir/server.log" -w -t 60 \
    -o "-c listen_addresses='' -c unix_socket_directories='$dir' -p $port -c fsync=${RINSCAL_PG_FSYNC:-off} -c max_connections=50" \
    start >/dev/null || { cat "$dir/server.log" >&2; exit 1; }
}
as_server() {
  if [ "$(id -u)" -eq 0 ]; then runuser -u postgres -- "$@"; else "$@"; fi
}
case "$action" in
  start)
    # The socket path must fit in sun_path (108 bytes).
    if [ ${#dir} -gt 80 ]; then echo "pg_cluster.sh: $dir: path too long for a Unix socket" >&2; exit 1; fi
    if [ -f "$dir/data/postmaster.pid" ]; then as_server "$bindir/pg_ctl" -D "$dir/data" -m immediate stop >/dev/null 2>&1 || true; fi
    rm -rf "$dir"
    mkdir -p "$dir"
    [ "$(id -u)" -eq 0 ] && chown postgres "$dir"
    auth=(--auth=trust)
    if [ -n "${3:-}" ]; then  # a password: the server asks for it (SCRAM)
      printf '%s\n' "$3" > "$dir/pwfile"
      [ "$(id -u)" -eq 0 ] && chown postgres "$dir/pwfile"
      auth=(--auth=scram-sha-256 "--pwfile=$dir/pwfile")
    fi
    as_server "$bindir/initdb" -D "$dir/data" -U rinscal "${auth[@]}" -E UTF8 --locale=C.UTF-8 >"$dir/initdb.log" 2>&1 \
      || { cat "$dir/initdb.log" >&2; exit 1; }
    rm -f "$dir/pwfile"
    server_start
    echo "postgresql://rinscal@localhost:$port/postgres?host=$dir"
    ;;
  stop)
    [ -f "$dir/data/postmaster.pid" ] && as_server "$bindir/pg_ctl" -D "$dir/data" -m "${3:-fast}" -w stop >/dev/null
    ;;
  restart) server_start ;;
  *) echo "pg_cluster.sh: unknown action $action" >&2; exit 2 ;;
esac

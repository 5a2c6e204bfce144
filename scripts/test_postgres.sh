#!/usr/bin/env bash
# A throwaway PostgreSQL server for the distributed-study tests.
#   scripts/test_postgres.sh start DIR   installs PostgreSQL if missing (Debian), starts a server
#                                        with its data in DIR on a free loopback port and prints
#                                        the optuna storage URL
#   scripts/test_postgres.sh stop DIR    stops it and removes DIR
#   scripts/test_postgres.sh pause DIR   stops the server, keeping its data and port (a fault test's
#                                        server restart)
#   scripts/test_postgres.sh resume DIR  starts it again on the same port
set -euo pipefail
cmd=${1:?usage: test_postgres.sh start|stop|pause|resume DIR}
dir=${2:?usage: test_postgres.sh start|stop|pause|resume DIR}

as_owner() {  # initdb and postgres refuse to run as root
    if [ "$(id -u)" = 0 ]; then runuser -u postgres -- "$@"; else "$@"; fi
}

bindir() {
    ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1
}

case "$cmd" in
start)
    if [ -z "$(bindir)" ] || [ ! -x "$(bindir)/initdb" ]; then
        echo "installing PostgreSQL (Debian package postgresql)" >&2
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -qq >&2 && apt-get install -y -qq postgresql >&2
    fi
    bin=$(bindir)
    mkdir -p "$dir"
    [ "$(id -u)" = 0 ] && chown postgres "$dir"
    as_owner "$bin/initdb" -D "$dir/data" -A trust -U postgres >/dev/null
    port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
    echo "$port" >"$dir/port"
    as_owner "$bin/pg_ctl" -D "$dir/data" -l "$dir/server.log" -w \
        -o "-c listen_addresses=127.0.0.1 -p $port -k $dir -c max_connections=50 -c fsync=off" start >/dev/null
    as_owner "$bin/createdb" -h 127.0.0.1 -p "$port" -U postgres cdpr_test
    echo "postgresql://postgres@127.0.0.1:$port/cdpr_test"
    ;;
stop)
    bin=$(bindir)
    if [ -d "$dir/data" ]; then as_owner "$bin/pg_ctl" -D "$dir/data" -m fast -w stop >/dev/null || true; fi
    rm -rf "$dir"
    ;;
pause)
    as_owner "$(bindir)/pg_ctl" -D "$dir/data" -m fast -w stop >/dev/null
    ;;
resume)
    port=$(cat "$dir/port")
    as_owner "$(bindir)/pg_ctl" -D "$dir/data" -l "$dir/server.log" -w \
        -o "-c listen_addresses=127.0.0.1 -p $port -k $dir -c max_connections=50 -c fsync=off" start >/dev/null
    ;;
*)
    echo "usage: test_postgres.sh start|stop|pause|resume DIR" >&2; exit 2 ;;
esac

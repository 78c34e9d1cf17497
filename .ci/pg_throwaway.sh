# Source me: a throwaway PostgreSQL server on loopback for the registry tests.
#   pg_throwaway_start   installs Debian's postgresql where missing, runs initdb in a temporary
#                        folder (as the postgres user when we are root: initdb refuses root),
#                        starts the server on a free 127.0.0.1 port and exports
#                        INCLICAL_TEST_PG_URL=postgresql://postgres@127.0.0.1:PORT/inclical_test
#   pg_throwaway_stop    stops it and removes the folder (safe to call twice; use it in a trap)
# Works on Debian 12 (PostgreSQL 15) and 13 (PostgreSQL 17): the newest installed major is used.

_pg_log() { printf '[pg] %s\n' "$*" >&2; }

_pg_bindir() {
  local d
  d=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1)
  [ -n "$d" ] && [ -x "$d/initdb" ] && printf '%s' "$d"
}

_pg_as() {  # run a command as the cluster's owner
  if [ "$(id -u)" = 0 ]; then runuser -u postgres -- "$@"; else "$@"; fi
}

pg_throwaway_start() {
  local bin
  bin=$(_pg_bindir) || true
  if [ -z "$bin" ]; then
    if [ "$(id -u)" != 0 ] || ! command -v apt-get >/dev/null 2>&1; then
      _pg_log "no PostgreSQL server binaries and no way to install them"; return 1
    fi
    _pg_log "apt-get install postgresql"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends postgresql >/dev/null
    bin=$(_pg_bindir) || { _pg_log "postgresql installed but no initdb found"; return 1; }
  fi
  PG_THROWAWAY_DIR=$(mktemp -d /tmp/inclical-pg.XXXXXX)
  export PG_THROWAWAY_DIR
  [ "$(id -u)" = 0 ] && chown postgres: "$PG_THROWAWAY_DIR"
  local port
  port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()')
  _pg_as "$bin/initdb" -D "$PG_THROWAWAY_DIR/data" -U postgres -A trust -E UTF8 --no-locale >"$PG_THROWAWAY_DIR/initdb.log" 2>&1 \
    || { cat "$PG_THROWAWAY_DIR/initdb.log" >&2; return 1; }
  _pg_as "$bin/pg_ctl" -D "$PG_THROWAWAY_DIR/data" -l "$PG_THROWAWAY_DIR/server.log" -w -t 60 \
    -o "-c listen_addresses=127.0.0.1 -p $port -k $PG_THROWAWAY_DIR -c fsync=off" start >/dev/null \
    || { cat "$PG_THROWAWAY_DIR/server.log" >&2; return 1; }
  PG_THROWAWAY_BIN=$bin
  export PG_THROWAWAY_BIN
  _pg_as "$bin/createdb" -h 127.0.0.1 -p "$port" -U postgres inclical_test
  export INCLICAL_TEST_PG_URL="postgresql://postgres@127.0.0.1:$port/inclical_test"
  _pg_log "server up: $INCLICAL_TEST_PG_URL ($bin)"
}

pg_throwaway_stop() {
  if [ -n "${PG_THROWAWAY_DIR:-}" ] && [ -d "$PG_THROWAWAY_DIR/data" ]; then
    _pg_as "$PG_THROWAWAY_BIN/pg_ctl" -D "$PG_THROWAWAY_DIR/data" -m fast -w stop >/dev/null 2>&1 || true
    rm -rf "$PG_THROWAWAY_DIR"
    _pg_log "server stopped"
  fi
  PG_THROWAWAY_DIR=""
}

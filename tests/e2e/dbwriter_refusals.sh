#!/usr/bin/env bash
# diddy-dbwriter refuses, with one line naming the file and an exit of 1, what it cannot
# write safely: a file another dbwriter writes, a read-only directory or file, a file that
# is not a SQLite database; on a full disk it stops with the last commit intact.
source "$(dirname "$0")/dbwriter_lib.sh"

one_line() {  # the refusal is one line
  [ "$(grep -c . <<<"$1")" -le 2 ] || fail "more than one line of refusal: $1"  # + the path line
}

db="$WORK/wb.db"
start_dbwriter first --database "$db"
status=0
output=$("$DIDDY_BIN/diddy-dbwriter" --database "$db" 2>&1) || status=$?
[ "$status" -eq 1 ] || fail "a second writer exited $status: $output"
grep -Eq "another diddy-dbwriter \(pid $PID_first\) writes $db already" <<<"$output" || fail "unclear refusal: $output"
one_line "$output"
echo "ok - a second writer on the same file is refused naming the pid: $(tail -n 1 <<<"$output")"
stop_dbwriter first
start_dbwriter again --database "$db"
stop_dbwriter again
echo "ok - once the first is gone, a new writer starts"

# A read-only directory (a read-only mount: root ignores file modes) and a read-only file
# system under an existing whiteboard.
readonly_dir="$WORK/readonly"
mkdir -p "$readonly_dir"
expect_refusal "a read-only directory is refused" 1 \
  "cannot create the writer lock $readonly_dir/wb.db.writer-lock: Read-only file system: the directory of --database must be writable" \
  unshare -m bash -c "mount -t tmpfs -o ro tmpfs '$readonly_dir' && exec '$DIDDY_BIN/diddy-dbwriter' --database '$readonly_dir/wb.db'"
expect_refusal "an existing whiteboard on a file system now read-only is refused" 1 \
  "cannot create the writer lock .*Read-only file system" \
  unshare -m bash -c "mount --bind -o ro '$WORK' '$WORK' && exec '$DIDDY_BIN/diddy-dbwriter' --database '$db'"

# A read-only file in a writable directory, as a user the file's mode applies to.
user_dir="$WORK/user"
mkdir -p "$user_dir"
start_dbwriter maker --database "$user_dir/wb.db"
stop_dbwriter maker
chmod o+x "$WORK"
chown -R 65534:65534 "$user_dir"
chmod 444 "$user_dir/wb.db"
rm -f "$user_dir/wb.db-wal" "$user_dir/wb.db-shm"
expect_refusal "a read-only file is refused" 1 "cannot .*whiteboard $user_dir/wb.db: .*readonly.*make the file and its directory writable" \
  setpriv --reuid 65534 --regid 65534 --clear-groups "$DIDDY_BIN/diddy-dbwriter" --database "$user_dir/wb.db"

printf 'this is not a database\n%.0s' $(seq 300) >"$WORK/notes.txt"
expect_refusal "a file that is not a SQLite database is refused" 1 \
  "whiteboard $WORK/notes.txt: .*not a SQLite database: give another --database, or move the file away" \
  "$DIDDY_BIN/diddy-dbwriter" --database "$WORK/notes.txt"
cmp -s "$WORK/notes.txt" <(printf 'this is not a database\n%.0s' $(seq 300)) || fail "the refused file was changed"
echo "ok - the refused file is unchanged"

# A corrupt whiteboard: a good one with its pages overwritten in the middle.
start_dbwriter corrupt_maker --database "$WORK/corrupt.db"
feeder --count 2000 --rate 5000 >/dev/null
wait_until_read "$PID_corrupt_maker"  # all taken off the socket: SIGTERM commits what is queued
stop_dbwriter corrupt_maker
size=$(stat -c %s "$WORK/corrupt.db")
[ "$size" -gt 16384 ] || fail "the whiteboard to corrupt is only $size bytes"
dd if=/dev/urandom of="$WORK/corrupt.db" bs=4096 seek=2 count=2 conv=notrunc status=none
expect_refusal "a corrupt whiteboard is refused" 1 "whiteboard $WORK/corrupt.db.* corrupt" \
  "$DIDDY_BIN/diddy-dbwriter" --database "$WORK/corrupt.db"

# A full disk: a 1 MB file system, fed until it is full.
full_dir="$WORK/full"
mkdir -p "$full_dir"
cat >"$WORK/full_disk.sh" <<SH
set -u
mount -t tmpfs -o size=1m tmpfs '$full_dir'
'$DIDDY_BIN/db-commit-listener' --output '$WORK/commits.txt' & listener=\$!
'$DIDDY_BIN/diddy-dbwriter' --database '$full_dir/wb.db' >'$WORK/full.log' 2>&1 & writer=\$!
for _ in \$(seq 100); do grep -q "measurements from DIDDY_MEASUREMENT" '$WORK/full.log' && break; sleep 0.1; done
'$DIDDY_BIN/measurement-feeder' --count 100000 --rate 20000 >/dev/null &
feeder=\$!
status=0
wait \$writer || status=\$?
kill \$feeder 2>/dev/null; wait \$feeder 2>/dev/null
sleep 0.2
kill \$listener; wait \$listener 2>/dev/null
echo "exit \$status"
echo "integrity \$(sqlite3 '$full_dir/wb.db' 'PRAGMA integrity_check')"
echo "rows \$(sqlite3 '$full_dir/wb.db' 'SELECT COUNT(*) FROM measurement')"
echo "max \$(sqlite3 '$full_dir/wb.db' 'SELECT COALESCE(MAX(id), 0) FROM measurement')"
SH
: >"$WORK/commits.txt"
result=$(timeout 60 unshare -m bash "$WORK/full_disk.sh")
grep -q "^exit 1$" <<<"$result" || fail "on a full disk the writer did not exit 1: $result"
grep -Eq "error.*(disk is full|database or disk is full)" "$WORK/full.log" || fail "no clear error for the full disk"
[ "$(grep -c "full" "$WORK/full.log")" -le 3 ] || fail "the full disk floods the log"
grep -q "^integrity ok$" <<<"$result" || fail "after the full disk: $result"
announced=$(last_commit_field 1)
rows=$(sed -n 's/^rows //p' <<<"$result")
[ -n "$announced" ] && [ "$announced" -gt 0 ] || fail "nothing was announced before the disk filled"
[ "$rows" -ge "$announced" ] || fail "announced id $announced but only $rows rows remain"
echo "ok - a full disk: one error line ($(grep -m1 -o 'disk is full[^;]*' "$WORK/full.log" | head -1)), exit 1, integrity ok, $rows rows, every announced one (up to id $announced) there"

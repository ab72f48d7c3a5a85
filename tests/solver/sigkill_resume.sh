#!/usr/bin/env bash
# SIGKILL-resume test of the coupled solver's checkpoint (issue 11).
# Usage: sigkill_resume.sh DRIVER WORKDIR TRIALS
# For each scheme (FictitiousDomain<WithRotation> "fd", DirectForcing "df") one uninterrupted
# run gives the reference final state. Then TRIALS times (alternating schemes): start the
# driver, wait until it has taken a random number of steps S, kill it with SIGKILL (kill -9,
# asynchronous: it may land mid-step or mid-checkpoint-write), resume it from its last
# checkpoint in a new process, and compare the final state (the whole coupled state as a
# checkpoint file) byte for byte with the reference. Passes when all TRIALS are identical;
# a trial whose process ended before the kill, or that resumed from no checkpoint, fails.
set -u
driver=$1
work=$2
trials=${3:-10}
steps_total=40   # t_end 0.04 s at dt = 1 ms (the plan's fluid step here)
every=4
pace=15          # ms per step, so that the poller can catch the process mid-run
rm -rf "$work"
mkdir -p "$work"
seed=${SIGKILL_SEED:-$(( $(date +%s) % 32768 ))}
RANDOM=$seed
echo "seed $seed (set SIGKILL_SEED to repeat)"

for scheme in fd df; do
  if ! "$driver" --scheme $scheme --every $every --out "$work/ref_$scheme" > "$work/ref_$scheme.log" 2>&1; then
    echo "reference run ($scheme) failed:"; cat "$work/ref_$scheme.log"; exit 1
  fi
  tail -n 1 "$work/ref_$scheme.log"
done

identical=0
for t in $(seq 1 "$trials"); do
  if (( t % 2 )); then scheme=fd; else scheme=df; fi
  dir="$work/trial_$t"
  kill_at=$(( every + RANDOM % (steps_total - every - 2) ))   # in [every, steps_total - 3]
  "$driver" --scheme $scheme --every $every --pace-ms $pace --out "$dir" > "$work/trial_$t.run1.log" 2>&1 &
  pid=$!
  while kill -0 $pid 2> /dev/null; do
    last=$(grep -c '^step ' "$work/trial_$t.run1.log")
    (( last - 1 >= kill_at )) && break   # "step 0" is the initial state
    sleep 0.002
  done
  kill -KILL $pid 2> /dev/null
  wait $pid
  status=$?
  reached=$(( $(grep -c '^step ' "$work/trial_$t.run1.log") - 1 ))
  if (( status != 137 )); then
    echo "trial $t ($scheme): the process was not killed (exit status $status) - FAIL"; continue
  fi
  if ! "$driver" --scheme $scheme --every $every --resume --out "$dir" > "$work/trial_$t.run2.log" 2>&1; then
    echo "trial $t ($scheme): resume failed - FAIL"; cat "$work/trial_$t.run2.log"; continue
  fi
  from=$(sed -n 's/^resumed from step //p' "$work/trial_$t.run2.log")
  if [[ -z "$from" ]]; then
    echo "trial $t ($scheme): killed after step $reached, but no checkpoint was resumed - FAIL"; continue
  fi
  if cmp -s "$dir/final.bin" "$work/ref_$scheme/final.bin"; then
    identical=$(( identical + 1 ))
    echo "trial $t ($scheme): SIGKILL after step $reached (target $kill_at), resumed from step $from: identical"
  else
    echo "trial $t ($scheme): SIGKILL after step $reached, resumed from step $from: final state DIFFERS - FAIL"
    cmp "$dir/final.bin" "$work/ref_$scheme/final.bin" | head -n 1
  fi
done
echo "$identical of $trials trials identical to the uninterrupted run"
(( identical == trials ))

# Sourced by the robot cases: starts the emulated wheel-legged robot (sim-run wheel-leg --serve;
# unpaced, or at $pace; with the link faults $faults when set, and the self-test failing for the
# image versions $fails) on the pty ./robot, its log in served.csv, its summary in served.json and
# its messages in serve.log, and stops it when the case's shell exits. It ends by itself after
# 20 s without a byte from the host, so a case that dies early leaves nothing running.
sim-run wheel-leg --serve robot --pace "${pace:-none}" --idle-exit 20 ${faults:+--link-faults "$faults"} ${fails:+--self-test-fails "$fails"} --summary served.json -o served.csv 2> serve.log &
robot_pid=$!
trap 'kill $robot_pid 2> /dev/null; wait $robot_pid 2> /dev/null' EXIT
# stops the robot and waits for its log and summary
stop_robot() {
  kill $robot_pid
  wait $robot_pid
}

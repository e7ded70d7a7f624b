# near.sh A.json B.json TOL: the final_pose x and y of two sim-run wheel-leg summaries within TOL
# metres of each other (exit 1, saying by how much, when not).
pose() { awk '/"final_pose"/ {p = 1} p && /"x":/ {gsub(/[",]/, ""); x = $2} p && /"y":/ {gsub(/[",]/, ""); y = $2; print x, y; exit}' "$1"; }
read -r xa ya < <(pose "$1")
read -r xb yb < <(pose "$2")
awk -v xa="$xa" -v ya="$ya" -v xb="$xb" -v yb="$yb" -v tol="$3" 'BEGIN {
  d = sqrt((xa - xb) ^ 2 + (ya - yb) ^ 2)
  printf "final poses (%s, %s) and (%s, %s): %.6f m apart (at most %s)\n", xa, ya, xb, yb, d, tol
  exit !(d <= tol && xa != "" && xb != "")
}'

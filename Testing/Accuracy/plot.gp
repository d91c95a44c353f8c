# Error against run time, log-log: one panel per shape (rows) and shininess (columns), one
# light; one curve per method (its points are the tessellation levels, coarse to fine), the
# scene's Pareto front ringed and joined. Reads the benchmark's CSV:
#   gnuplot -e "csv='Results/accuracy.csv'; png='Results/accuracy.png'" plot.gp
# Columns: 1 shape, 2 lights, 3 shininess, 7 method, 10 time_ms_median, 14 rms_interior,
# 25 pareto.
set terminal png size 1350,1080 font "DejaVu Sans,9"
set output png
set datafile separator ","
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set grid xtics ytics mxtics mytics lc rgb "#dddddd"
set xlabel "median render time (ms)"
set ylabel "RMS error, interior pixels"
set xrange [0.5:400]
set yrange [1e-6:0.3]

methods = "flat gouraud-perspective gouraud-screen phong-perspective phong-screen vtk-flat vtk-gouraud vtk-phong"
titles = "ScanShade-flat ScanShade-Gouraud ScanShade-Gouraud(screen) ScanShade-Phong ScanShade-Phong(screen) VTK-flat VTK-Gouraud VTK-Phong"
set style line 1 lc rgb "#1f77b4" lw 2 pt 7 ps 0.9
set style line 2 lc rgb "#2ca02c" lw 2 pt 5 ps 0.9
set style line 3 lc rgb "#2ca02c" lw 1 dt 2 pt 4 ps 0.9
set style line 4 lc rgb "#d62728" lw 2 pt 9 ps 1.0
set style line 5 lc rgb "#d62728" lw 1 dt 2 pt 8 ps 1.0
set style line 6 lc rgb "#7f7f7f" lw 1 dt 3 pt 6 ps 0.8
set style line 7 lc rgb "#9467bd" lw 1 dt 3 pt 12 ps 0.9
set style line 8 lc rgb "#ff7f0e" lw 1.5 pt 13 ps 0.9

set multiplot layout 3,3 title "Error against time: flat, Gouraud and Phong shading (640x480, one positional light, lecture attenuation; points = tessellation levels)"
panel = 0
do for [s in "sphere torus wave"] {
  do for [t in "5 30 200"] {
    panel = panel + 1
    set title sprintf("%s, t = %s", s, t)
    if (panel == 1) { set key top right font ",8" spacing 0.9 opaque box } else { unset key }
    plot for [i=1:words(methods)] csv skip 1 \
           using ((strcol(1) eq s && $2 == 1 && $3 == t + 0 && strcol(7) eq word(methods, i)) ? $10 : 1/0):14 \
           with linespoints ls i title word(titles, i), \
         csv skip 1 using ((strcol(1) eq s && $2 == 1 && $3 == t + 0 && $25 == 1) ? $10 : 1/0):14 \
           smooth unique with lines lc rgb "black" lw 1 dt 4 notitle, \
         csv skip 1 using ((strcol(1) eq s && $2 == 1 && $3 == t + 0 && $25 == 1) ? $10 : 1/0):14 \
           with points pt 6 ps 2.2 lw 1.5 lc rgb "black" title "Pareto front"
  }
}
unset multiplot

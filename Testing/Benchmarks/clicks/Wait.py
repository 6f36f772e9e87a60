# Run first by ClickBenchmark.xml in ParaView's Python shell: holds the GUI
# while benchmark_clicks.sh resizes the window to 1600 x 1000 (the X server
# resizes it now; Qt lays it out once this returns).
import time

time.sleep(8)

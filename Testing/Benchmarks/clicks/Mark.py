# Run by ClickBenchmark.xml just before the filter's Apply: appends the time
# (milliseconds since the epoch) that benchmark_clicks.sh times the first
# region picture from.
import os
import time

with open(os.environ["GVE_CLICK_TIMING_LOG"], "a") as log:
    log.write("mark %d\n" % int(time.time() * 1000))

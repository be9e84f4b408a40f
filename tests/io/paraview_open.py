# Opens an rbcx results.xdmf with ParaView's default reader for the file (what the GUI's File >
# Open picks) and prints what it read: the reader, the time steps, and per step the points,
# cells and bounds. Run with the system python3 that has python3-paraview.
import sys

from paraview.simple import OpenDataFile, servermanager

reader = OpenDataFile(sys.argv[1])
print("reader", reader.GetXMLName())
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
print("steps", len(times))
for t in times or [None]:
    if t is None:
        reader.UpdatePipeline()
    else:
        reader.UpdatePipeline(t)
    data = servermanager.Fetch(reader)
    print("time", t, "points", data.GetNumberOfPoints(), "cells", data.GetNumberOfCells(),
          "xmax %.6f" % data.GetBounds()[1])

# Run by ExploreInDock.xml in ParaView's Python shell before the filter's
# first Apply: the playback's clicks and checks were recorded on the k = 6
# cut of the landed start (InitialOpacities = Suggested); the default
# Materials start (more regions on the Cranium) is checked by
# pv.HistogramHierarchy and pv.FirstPicture.
from paraview.simple import FindSource

FindSource("HistogramHierarchy1").InitialOpacities = "Suggested"

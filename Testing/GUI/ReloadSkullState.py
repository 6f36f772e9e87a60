# Run by SkullInThreeActions.xml after Edit > Delete All: loads the state
# file CheckSkullAlone.py saved, as File > Load State would, so the dock
# must follow the filter the state file makes without a click on it.
import os

from paraview.simple import *

LoadState(os.path.join(os.environ["GVE_GUI_DIR"], "skull.pvsm"))

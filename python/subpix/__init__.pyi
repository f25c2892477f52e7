from ._subpix import *
from ._subpix import __version__ as __version__, opencv_version as opencv_version, error as error

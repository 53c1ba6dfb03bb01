"""CurviFlow: texture-based flow visualization on curvilinear grids (VTK modules).

    from curviflow import vtkCToCSpaceResample, vtkCurvilinearFlowSource
"""
# The VTK modules our classes derive from must be imported first.
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkRenderingCore  # noqa: F401
# The OpenGL implementations the GPU classes need (the render window, volume mappers): VTK
# registers them in the consumer, and importing them is how a Python consumer does.
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

from .CurviFlowFilters import *  # noqa: F401,F403
from .CurviFlowIO import *  # noqa: F401,F403
from .CurviFlowRendering import *  # noqa: F401,F403

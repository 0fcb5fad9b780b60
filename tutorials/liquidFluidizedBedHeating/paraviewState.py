"""ParaView state file for a run of the flagship: the particles (spheres of their diameter)
coloured by T, left, beside the water's T, right, one viridis scale from the cold inlet
(298.15 K) to the hot one (373.15 K), the two views' cameras linked, the animation over the
written times.
    pvpython paraviewState.py <case dir> <out.pvsm> [Tlow Thigh]
then paraview --state=<out.pvsm> (the data file's path is the one given here).
"""
import os, sys
from paraview.simple import *
case = os.path.abspath(sys.argv[1])
Tlow, Thigh = (float(sys.argv[3]), float(sys.argv[4])) if len(sys.argv) > 4 else (298.15, 373.15)
foam = os.path.join(case, os.path.basename(case) + '.foam')
r = OpenFOAMReader(registrationName='case', FileName=foam)
r.MeshRegions = ['internalMesh', 'lagrangian/thermalDEMCloud']
r.CellArrays = ['T', 'alpha', 'U']
r.LagrangianArrays = ['T', 'd', 'U']
r.UpdatePipelineInformation()
cloud = ExtractBlock(registrationName='particles', Input=r, Selectors=['/Root/lagrangian/thermalDEMCloud'])
fluid = ExtractBlock(registrationName='fluid', Input=r, Selectors=['/Root/internalMesh'])
layout = CreateLayout('particles and fluid T')
left = CreateView('RenderView'); AssignViewToLayout(view=left, layout=layout, hint=0)
layout.SplitHorizontal(0, 0.5)
right = CreateView('RenderView'); AssignViewToLayout(view=right, layout=layout, hint=2)
tlut = GetColorTransferFunction('T')
tlut.ApplyPreset('Viridis (matplotlib)', True)
tlut.RescaleTransferFunction(Tlow, Thigh)
tlut.AutomaticRescaleRangeMode = 'Never'
g = Glyph(registrationName='spheres', Input=cloud, GlyphType='Sphere')
g.ScaleArray = ['POINTS', 'd']
g.ScaleFactor = 1.0
g.GlyphMode = 'All Points'
gd = Show(g, left); ColorBy(gd, ('POINTS', 'T')); gd.LookupTable = tlut
gd.SetScalarBarVisibility(left, True)
sd = Show(fluid, right); ColorBy(sd, ('CELLS', 'T')); sd.LookupTable = tlut
sd.SetScalarBarVisibility(right, True)
fluid.UpdatePipeline(r.TimestepValues[-1])
b = fluid.GetDataInformation().GetBounds()
c = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
for v in (left, right):
    v.OrientationAxesVisibility = 0
    v.CameraFocalPoint = c
    v.CameraPosition = [c[0], c[1], c[2] + 3 * (b[3] - b[2])]
    v.CameraViewUp = [0, 1, 0]
    v.CameraParallelProjection = 1
    v.CameraParallelScale = 0.55 * (b[3] - b[2])
AddCameraLink(left, right, 'same view')
bar = GetScalarBar(tlut, left); bar.Title = 'particle T [K]'; bar.ComponentTitle = ''; bar.WindowLocation = 'Upper Right Corner'
bar2 = GetScalarBar(tlut, right); bar2.Title = 'fluid T [K]'; bar2.ComponentTitle = ''; bar2.WindowLocation = 'Upper Right Corner'
an = GetAnimationScene(); an.UpdateAnimationUsingDataTimeSteps()
SaveState(sys.argv[2])
print('state saved:', sys.argv[2], 'times', len(r.TimestepValues))

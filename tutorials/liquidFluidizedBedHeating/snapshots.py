# ParaView (pvbatch) script: particles coloured by temperature beside the fluid temperature
# field at 0, 2, 5, 10 and 15 s (the seed's Figs. 3-4), from the case's own output through
# ParaView's OpenFOAM reader, so what a user opens in ParaView is what this shows.
# Colour: viridis (perceptual), one scale for particles and fluid, spanning each frame's own
# temperatures (at least 1 K), so that every frame shows its differences; the colour bar gives
# the numbers.
#     xvfb-run -a pvbatch snapshots.py <case>          (writes <case>/plots/snapshot_*.png)
import os
import sys

from paraview.simple import (ProgrammableSource, OpenFOAMReader, ExtractBlock, Glyph, Transform, Show, Hide,
                             CreateView, GetColorTransferFunction, SaveScreenshot, Text,
                             GetAnimationScene, GetScalarBar)

case = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else 'run')
times_wanted = [float(a) for a in sys.argv[2:]] or [0, 2, 5, 10, 15]
foam = os.path.join(case, os.path.basename(case) + '.foam')
if not os.path.exists(foam):
    open(foam, 'w').close()
out = os.path.join(case, 'plots')
os.makedirs(out, exist_ok=True)

reader = OpenFOAMReader(FileName=foam)
reader.SkipZeroTime = 0
reader.SMProxy.InvokeCommand('Refresh')     # the property takes effect on a refresh
reader.MeshRegions = ['internalMesh', 'lagrangian/thermalDEMCloud']
reader.CellArrays = ['T', 'alpha']
reader.LagrangianArrays = ['T', 'd']
reader.UpdatePipelineInformation()
available = list(reader.TimestepValues)

fluid = ExtractBlock(Input=reader)
fluid.Selectors = ['/Root/internalMesh']
parts = ExtractBlock(Input=reader)
parts.Selectors = ['/Root/lagrangian/thermalDEMCloud']
spheres = Glyph(Input=parts, GlyphType='Sphere')
spheres.ScaleArray = ['POINTS', 'd']
spheres.ScaleFactor = 1.0
spheres.GlyphMode = 'All Points'
spheres.GlyphType.ThetaResolution = 12
spheres.GlyphType.PhiResolution = 12
# t = 0: the solver starts from constant/particlePositions (no 0/lagrangian): show those
# centres, at the initial 25 C
initial = ProgrammableSource(OutputDataSetType='vtkPolyData')
initial.Script = '''
import re
import vtk
pts = vtk.vtkPoints()
num = r'([-+0-9.eE]+)'
for line in open(%r):
    m = re.match(r'^\\(\\s*' + num + r'\\s+' + num + r'\\s+' + num + r'\\s*\\)\\s*$', line)
    if m:
        pts.InsertNextPoint(*[float(v) for v in m.groups()])
out = self.GetPolyDataOutput()
out.SetPoints(pts)
for name, value in (('T', 298.15), ('d', 0.0015)):
    a = vtk.vtkDoubleArray()
    a.SetName(name)
    a.SetNumberOfTuples(pts.GetNumberOfPoints())
    a.Fill(value)
    out.GetPointData().AddArray(a)
''' % os.path.join(case, 'constant', 'particlePositions')
spheres0 = Glyph(Input=initial, GlyphType='Sphere')
spheres0.ScaleArray = ['POINTS', 'd']
spheres0.ScaleFactor = 1.0
spheres0.GlyphMode = 'All Points'
moved = Transform(Input=fluid)
moved.Transform.Translate = [0.065, 0, 0]      # fluid field to the right of the particles

view = CreateView('RenderView')
view.ViewSize = [520, 1500]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
lut = GetColorTransferFunction('T')
lut.ApplyPreset('Viridis (matplotlib)', True)
lut.AutomaticRescaleRangeMode = 'Never'

sd = Show(spheres, view)
sd.ColorArrayName = ['POINTS', 'T']
sd.LookupTable = lut
sd0 = Show(spheres0, view)
sd0.ColorArrayName = ['POINTS', 'T']
sd0.LookupTable = lut
fd = Show(moved, view)
fd.ColorArrayName = ['CELLS', 'T']
fd.LookupTable = lut
bar = GetScalarBar(lut, view)
bar.Title = 'T [K]'
bar.ComponentTitle = ''
bar.TitleColor = [0, 0, 0]
bar.LabelColor = [0, 0, 0]
bar.TitleFontSize = 18
bar.LabelFontSize = 16
bar.Visibility = 1
bar.WindowLocation = 'Any Location'
bar.Position = [0.74, 0.30]
bar.ScalarBarLength = 0.40
bar.AutomaticLabelFormat = 0
label = Text()
ld = Show(label, view)
ld.Color = [0, 0, 0]
ld.FontSize = 18
ld.WindowLocation = 'Upper Center'
ld.Justification = 'Center'

# the two columns (0 .. 0.116 m wide, 0.75 m tall) in the left part of the view, the title
# above them and the colour bar to their right
view.CameraPosition = [0.095, 0.395, 1.2]
view.CameraFocalPoint = [0.095, 0.395, 0]
view.CameraViewUp = [0, 1, 0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 0.43


def frame_range(t):
    """Lowest and highest T of the particles and the fluid at t, widened to at least 1 K."""
    lo, hi = float('inf'), -float('inf')
    for src, kind in ((spheres if t > 0 else spheres0, 'POINTS'), (fluid, 'CELLS')):
        src.UpdatePipeline(t)
        arrays = src.PointData if kind == 'POINTS' else src.CellData
        if 'T' in arrays.keys():
            a, b = arrays['T'].GetRange()
            lo, hi = (a if a < lo else lo), (b if b > hi else hi)   # pvbatch's min is numpy's
    if hi - lo < 1:
        mid = 0.5 * (lo + hi)
        lo, hi = mid - 0.5, mid + 0.5
    return lo, hi


def ticks(lo, hi, most=6):
    """Round values between lo and hi, at most `most` of them, at a step of 1, 2 or 5 x 10^k."""
    import math
    base = 10 ** math.floor(math.log10((hi - lo) / most))
    step = next(f * base for f in (1, 2, 5, 10) if (hi - lo) / (f * base) <= most)
    first = math.ceil(lo / step)
    return [k * step for k in range(first, int(math.floor(hi / step)) + 1)], step


scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
written = []
for t in times_wanted:
    near = [a for a in available if abs(a - t) < 1e-6]
    if not near:
        print('snapshots.py: no output at t = %g s, skipped' % t)
        continue
    sd.Visibility = int(t > 0)
    sd0.Visibility = int(t == 0)
    scene.AnimationTime = near[0]
    view.ViewTime = near[0]
    lo, hi = frame_range(near[0])
    lut.RescaleTransferFunction(lo, hi)
    values, step = ticks(lo, hi)
    bar.UseCustomLabels = 1
    bar.CustomLabels = values
    bar.AddRangeLabels = 0
    bar.LabelFormat = '%.0f' if step >= 1 else '%.1f' if step >= 0.1 else '%.2f'
    label.Text = 't = %g s\nleft: particles    right: fluid\ncolours: this frame\'s range' % t
    name = os.path.join(out, 'snapshot_t%05.2f.png' % t)
    SaveScreenshot(name, view, ImageResolution=[520, 1500])
    written.append(name)
print('snapshots.py: wrote %s' % ' '.join(written))

# pvpython paraviewReads.py <case>.foam: ParaView's OpenFOAM reader on the case, as
# `paraview <case>.foam` opens it; fails unless it finds the fluid's T and the cloud.
import sys

from paraview.simple import OpenFOAMReader, ExtractBlock

reader = OpenFOAMReader(FileName=sys.argv[1])
reader.MeshRegions = ['internalMesh', 'lagrangian/thermalDEMCloud']
reader.CellArrays = ['T']
reader.UpdatePipelineInformation()
last = reader.TimestepValues[-1]
cloud = ExtractBlock(Input=reader, Selectors=['/Root/lagrangian/thermalDEMCloud'])
cloud.UpdatePipeline(last)
fluid = ExtractBlock(Input=reader, Selectors=['/Root/internalMesh'])
fluid.UpdatePipeline(last)
n = cloud.GetDataInformation().GetNumberOfPoints()
cells = fluid.GetDataInformation().GetNumberOfCells()
has_T = 'T' in fluid.CellData.keys()
print('paraviewReads: t = %g s: %d cells (T: %s), %d particles' % (last, cells, has_T, n))
sys.exit(0 if n > 0 and cells > 0 and has_T else 1)

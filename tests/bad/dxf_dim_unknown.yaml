params:
  w: {dxf_dim: {file: dxf_dim_unknown.dxf, name: width}}
objects: []

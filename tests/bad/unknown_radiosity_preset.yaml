settings: {radiosity: Radiosity_Nromal}
objects: []

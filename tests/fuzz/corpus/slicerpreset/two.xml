<?xml version="1.0" encoding="UTF-8"?>
<MRML>
  <VolumeProperty name="CT-Seed" shade="1" ambient="0.1" diffuse="0.9" specular="0.2" specularPower="10" interpolation="1" gradientOpacity="4 0 1 255 1" scalarOpacity="12 -3024 0 143.5 0 166.2 0.68 214.3 0.69 419.7 0.83 3071 0.8" colorTransfer="12 -3024 0 0 0 166.2 0.88 0.6 0.29 3071 0.82 0.65 1"/>
  <VolumeProperty name="Step" scalarOpacity="8 0 0 10 0 10 1 20 1" colorTransfer="8 0 1 0 0 20 0 0 1"/>
</MRML>

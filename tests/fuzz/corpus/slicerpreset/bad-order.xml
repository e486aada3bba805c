<MRML><VolumeProperty name="bad" scalarOpacity="4 5 0 1 2" colorTransfer="4 0 0 0 0"/></MRML>

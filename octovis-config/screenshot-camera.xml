<!DOCTYPE QGLVIEWER>
<!-- libQGLViewer viewer state for octovis-config/screenshot.sh: camera at (-45, -28, 38) m
     looking at (25, 0, 0) m, z up, 45 deg field of view, white background. The street of
     cndt sim runs along x, parked cars at y = +-7 m. octovis restores ./.qglviewer.xml at start. -->
<QGLViewer version="2.6.3">
  <State stereo="false">
    <foregroundColor red="180" green="180" blue="180"/>
    <backgroundColor red="255" green="255" blue="255"/>
  </State>
  <Display gridIsDrawn="false" FPSIsDisplayed="false" cameraIsEdited="false" axisIsDrawn="false"/>
  <Camera>
    <Parameters Type="PERSPECTIVE" sceneRadius="135.615" zNearCoefficient="0.005" orthoCoef="0.414214" fieldOfView="0.785398" zClippingCoefficient="1.73205">
      <SceneCenter x="25.0" y="0.0" z="0.0"/>
    </Parameters>
    <Stereo physScreenWidth="0.5" IODist="0.062" focusDistance="84.427"/>
    <ManipulatedCameraFrame>
      <position x="-45.0" y="-28.0" z="38.0"/>
      <orientation q0="0.434206" q1="-0.293972" q2="-0.477373" q3="0.705096"/>
      <ManipulatedParameters wheelSens="-1" rotSens="1" spinSens="0.3" zoomSens="1" transSens="1"/>
      <ManipulatedCameraParameters zoomsOnPivotPoint="false" flySpeed="1.35615" rotatesAroundUpVector="false">
        <sceneUpVector x="0" y="0" z="1"/>
      </ManipulatedCameraParameters>
    </ManipulatedCameraFrame>
  </Camera>
</QGLViewer>

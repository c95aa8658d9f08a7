<?xml version="1.0" ?>
<!-- The ParaView GUI as a new user meets the filter (paraview - -test-script): the scene opened
     with - -data is applied, Filters > Alphabetical > Global Cube Radiosity is chosen and applied
     with every property at its default. - -test-baseline then compares the render view with the
     lit slice. -->
<pqevents>
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Alphabetical" command="activate" arguments="GlobalCubeRadiosity" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
</pqevents>

<?xml version="1.0" encoding="utf-8" ?>
<!--
  A two-stage spur gearbox in libcosim: two gearpair instances and the shaft
  between them (examples/two_stage_gearbox.py, docs/drivetrain.md "Two-stage gearbox").

  Chain: the speed-held drive on stage 1's pinion (2000 rpm, T1 = 300 N.m
  feed-forward), stage 1 (25/50), its gear's shaft (loadMode 1: a 30 mm x
  200 mm steel shaft inside stage 1), stage 2's pinion (30/60), stage 2's
  gear with the load T2 = 1200 N.m (= 300 x 2 x 2, the torque that balances
  the drive's feed-forward). Both pairs: m = 3 mm, 20 deg, standard centre
  distances m (z1 + z2)/2, tips m (z + 2), roots m (z - 2.5) (ISO 53
  profile A), damping ratio 0.05 on the mesh (dampingModel 0, set below)
  unless the script overrides it (its option damping-model).

  Connections (explicit, at every communication step):
    stage2.phi1   -> stage1.flangeAngle   (the shaft's far end)
    stage2.omega1 -> stage1.flangeSpeed
    stage1.loadTorque -> stage2.T1        (the shaft torque drives stage 2)
-->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
    <StartTime>0.0</StartTime>
    <BaseStepSize>2e-5</BaseStepSize>
    <Algorithm>fixedStep</Algorithm>
    <Simulators>
        <Simulator name="stage1" source="gearpair.fmu" stepSize="2e-5">
            <InitialValues>
                <InitialValue variable="z1"><Integer value="25"/></InitialValue>
                <InitialValue variable="z2"><Integer value="50"/></InitialValue>
                <InitialValue variable="module"><Real value="0.003"/></InitialValue>
                <InitialValue variable="centerDistance"><Real value="0.1125"/></InitialValue>
                <InitialValue variable="outsideDiameter1"><Real value="0.081"/></InitialValue>
                <InitialValue variable="outsideDiameter2"><Real value="0.156"/></InitialValue>
                <InitialValue variable="rootDiameter1"><Real value="0.0675"/></InitialValue>
                <InitialValue variable="rootDiameter2"><Real value="0.1425"/></InitialValue>
                <InitialValue variable="nominalSpeed"><Real value="209.43951023931956"/></InitialValue>
                <InitialValue variable="referenceSpeed"><Real value="209.43951023931956"/></InitialValue>
                <InitialValue variable="dampingModel"><Integer value="0"/></InitialValue>
                <InitialValue variable="driveMode"><Integer value="1"/></InitialValue>
                <InitialValue variable="loadMode"><Integer value="1"/></InitialValue>
                <InitialValue variable="T1"><Real value="300.0"/></InitialValue>
                <InitialValue variable="T2"><Real value="600.0"/></InitialValue>
                <InitialValue variable="flangeSpeed"><Real value="104.71975511965978"/></InitialValue>
            </InitialValues>
        </Simulator>
        <Simulator name="stage2" source="gearpair.fmu" stepSize="2e-5">
            <InitialValues>
                <InitialValue variable="z1"><Integer value="30"/></InitialValue>
                <InitialValue variable="z2"><Integer value="60"/></InitialValue>
                <InitialValue variable="module"><Real value="0.003"/></InitialValue>
                <InitialValue variable="centerDistance"><Real value="0.135"/></InitialValue>
                <InitialValue variable="outsideDiameter1"><Real value="0.096"/></InitialValue>
                <InitialValue variable="outsideDiameter2"><Real value="0.186"/></InitialValue>
                <InitialValue variable="rootDiameter1"><Real value="0.0825"/></InitialValue>
                <InitialValue variable="rootDiameter2"><Real value="0.1725"/></InitialValue>
                <InitialValue variable="nominalSpeed"><Real value="104.71975511965978"/></InitialValue>
                <InitialValue variable="dampingModel"><Integer value="0"/></InitialValue>
                <InitialValue variable="driveMode"><Integer value="0"/></InitialValue>
                <InitialValue variable="T1"><Real value="600.0"/></InitialValue>
                <InitialValue variable="T2"><Real value="1200.0"/></InitialValue>
            </InitialValues>
        </Simulator>
    </Simulators>
    <Connections>
        <VariableConnection>
            <Variable simulator="stage2" name="phi1"/>
            <Variable simulator="stage1" name="flangeAngle"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="stage2" name="omega1"/>
            <Variable simulator="stage1" name="flangeSpeed"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="stage1" name="loadTorque"/>
            <Variable simulator="stage2" name="T1"/>
        </VariableConnection>
    </Connections>
</OspSystemStructure>

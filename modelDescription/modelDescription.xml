<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="gearpair" guid="{4853c6e4-527c-3569-b6cf-0a34538555ee}" description="Spur gear pair, two torsional degrees of freedom, with mesh damping from a transient EHL solution of each tooth contact (Li and Kahraman 2011)" version="0.1.0" generationTool="gearpair 0.1.0 (Rust, src/fmi2/xml.rs)" generationDateAndTime="2026-12-12T00:00:00Z" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="gearpair" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
      <DisplayUnit name="um" factor="1000000.0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
      <DisplayUnit name="GPa" factor="1e-9"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1.0" offset="-273.15"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="1/Pa">
      <BaseUnit kg="-1" m="1" s="2"/>
      <DisplayUnit name="1/GPa" factor="1e9"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/um" factor="1e-6"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, reset, state save and restore"/>
    <Category name="logStatusWarning" description="Warnings (always sent)"/>
    <Category name="logStatusDiscard" description="A step that could not be completed"/>
    <Category name="logOverload" description="Information (status fmi2OK): the first mesh force beyond the tooth strength of a run, and a summary at fmi2Terminate"/>
    <Category name="logOperatingMap" description="Information (status fmi2OK): the operating point left the EHL map&apos;s range (once per excursion, at most 3 lines per simulated second, the rest counted at fmi2Terminate; the nearest edge is used)"/>
    <Category name="logStatusError" description="Errors: bad arguments, bad parameters, illegal call sequence (always sent)"/>
    <Category name="logStatusFatal" description="Fatal errors: an internal failure (panic) of the FMU (always sent)"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.015" stepSize="1.5e-5"/>
  <ModelVariables>
    <ScalarVariable name="T1" valueReference="0" description="Torque applied to the pinion (driving). Its value at initialization is the nominal torque at which the mesh tables are built" causality="input" variability="continuous">
      <Real unit="N.m" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="T2" valueReference="1" description="Torque applied to the gear (load); the start value T1 z2/z1 balances T1. With loadMode 1 the shaft&apos;s torque at the start (psi_0 = T2 / shaftStiffness), not applied afterwards" causality="input" variability="continuous">
      <Real unit="N.m" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="referenceSpeed" valueReference="2" description="Reference speed of the speed-held drive (driveMode 1); start = nominalSpeed&apos;s start value: set it with nominalSpeed" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="209.43951023931953"/>
    </ScalarVariable>
    <ScalarVariable name="flangeAngle" valueReference="3" description="Absolute angle since the start of the flange at the far end of the gear&apos;s shaft (loadMode 1), e.g. the next stage&apos;s phi1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="flangeSpeed" valueReference="4" description="Speed of the flange at the far end of the gear&apos;s shaft (loadMode 1), e.g. the next stage&apos;s omega1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="209.43951023931953"/>
    </ScalarVariable>
    <ScalarVariable name="oilTemperature" valueReference="5" description="Oil temperature, 173.15 K (-100 degC) to 673.15 K (400 degC). Its value at initialization selects the lubricant data (ATF table, LK2011 Table 2) the tables are built with; during the run the EHL damping follows it through the operating map (oilTemperatureMin..oilTemperatureMax)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" min="173.15" max="673.15" start="323.15"/>
    </ScalarVariable>
    <ScalarVariable name="z1" valueReference="6" description="Number of teeth of the pinion" causality="parameter" variability="fixed" initial="exact">
      <Integer min="5" max="2000" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="z2" valueReference="7" description="Number of teeth of the gear" causality="parameter" variability="fixed" initial="exact">
      <Integer min="5" max="2000" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="module" valueReference="8" description="Normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-5" max="0.1" start="0.003"/>
    </ScalarVariable>
    <ScalarVariable name="pressureAngle" valueReference="9" description="Standard (generating) pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.17453292519943295" max="0.6108652381980153" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="faceWidth" valueReference="10" description="Face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-5" max="2.0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="centerDistance" valueReference="11" description="Operating centre distance; 0 (the start value) = derived: the zero-backlash centre distance of the profile shifts, a = m (z1 + z2)/2 cos(alpha)/cos(alpha_w); set it and the backlash follows from it; the value in use is the calculated parameter centerDistanceInUse" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="20.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="outsideDiameter1" valueReference="12" description="Outside (tip) diameter of the pinion; 0 (the start value) = derived from the basic rack, d + 2 m (addendumCoefficient + profileShift1) with the tip shortening k m that keeps the bottom clearance; the value in use is the calculated parameter tipDiameter1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="20.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="outsideDiameter2" valueReference="13" description="Outside (tip) diameter of the gear; 0 (the start value) = derived from the basic rack, d + 2 m (addendumCoefficient + profileShift2) with the tip shortening k m that keeps the bottom clearance; the value in use is the calculated parameter tipDiameter2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="20.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rootDiameter1" valueReference="14" description="Root diameter of the pinion; 0 (the start value) = derived from the basic rack, d - 2 m (dedendumCoefficient - profileShift1); the value in use is the calculated parameter rootDiameterInUse1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="20.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rootDiameter2" valueReference="15" description="Root diameter of the gear; 0 (the start value) = derived from the basic rack, d - 2 m (dedendumCoefficient - profileShift2); the value in use is the calculated parameter rootDiameterInUse2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="20.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="toothThickness1" valueReference="16" description="Circular tooth thickness of the pinion at the standard pitch circle; 0 (the start value) = derived, m (pi/2 + 2 profileShift1 tan(alpha)) - toothThicknessAllowance1; the value in use is the calculated parameter toothThicknessInUse1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="toothThickness2" valueReference="17" description="Circular tooth thickness of the gear at the standard pitch circle; 0 (the start value) = derived, m (pi/2 + 2 profileShift2 tan(alpha)) - toothThicknessAllowance2; the value in use is the calculated parameter toothThicknessInUse2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boreDiameter1" valueReference="18" description="Bore diameter of the pinion body (fillet foundation)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-5" max="20.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="boreDiameter2" valueReference="19" description="Bore diameter of the gear body (fillet foundation)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-5" max="20.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="youngsModulus" valueReference="20" description="Young&apos;s modulus of the gear material" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="GPa" min="1e8" max="1.2e12" start="2.07e11"/>
    </ScalarVariable>
    <ScalarVariable name="poissonRatio" valueReference="21" description="Poisson&apos;s ratio of the gear material" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="0.49" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="J1" valueReference="22" description="Polar moment of inertia of the pinion; 0 (the start value) = derived from the geometry: the steel disk (7850 kg/m3) from the bore to the standard pitch circle m z over the face width; the value in use is the calculated parameter inertia1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1e8" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J2" valueReference="23" description="Polar moment of inertia of the gear; 0 (the start value) = derived from the geometry: the steel disk (7850 kg/m3) from the bore to the standard pitch circle m z over the face width; the value in use is the calculated parameter inertia2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1e8" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta0" valueReference="24" description="Ambient viscosity (default: ATF table at oilTemperature; start shows 50 degC); setting it overrides the table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="1e-4" max="1000.0" start="0.0178"/>
    </ScalarVariable>
    <ScalarVariable name="rho0" valueReference="25" description="Ambient density (default: ATF table at oilTemperature; start shows 50 degC); setting it overrides the table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="500.0" max="2500.0" start="849.14"/>
    </ScalarVariable>
    <ScalarVariable name="alpha1" valueReference="26" description="Pressure-viscosity coefficient below pt (default: ATF table; start shows 50 degC); setting it overrides the table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/Pa" displayUnit="1/GPa" min="1e-10" max="1e-7" start="1.56e-8"/>
    </ScalarVariable>
    <ScalarVariable name="alpha2" valueReference="27" description="Pressure-viscosity coefficient above pt (default: ATF table; start shows 50 degC); setting it overrides the table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/Pa" displayUnit="1/GPa" min="1e-10" max="1e-7" start="2.4e-9"/>
    </ScalarVariable>
    <ScalarVariable name="pa" valueReference="28" description="Start pa of the cubic transition of the two-slope viscosity, LK2011 eq. 5 (default: ATF table; start shows 50 degC); setting it overrides the table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="GPa" min="1000000.0" max="1e10" start="4.06e8"/>
    </ScalarVariable>
    <ScalarVariable name="pb" valueReference="29" description="End pb of the cubic transition of the two-slope viscosity, LK2011 eq. 5 (default: ATF table; start shows 50 degC); setting it overrides the table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="GPa" min="1000000.0" max="1e10" start="8.12e8"/>
    </ScalarVariable>
    <ScalarVariable name="pt" valueReference="30" description="Transition pressure of the viscosity law (default: ATF table; start shows 50 degC); setting it overrides the table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="GPa" min="1000000.0" max="1e10" start="5.8e8"/>
    </ScalarVariable>
    <ScalarVariable name="tau0" valueReference="31" description="Eyring reference stress of the lubricant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="MPa" min="100000.0" max="1e8" start="5000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="nominalSpeed" valueReference="32" description="Pinion speed for the kinematic surface velocities and the initial rigid-body speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="-10000.0" max="10000.0" start="209.43951023931953"/>
    </ScalarVariable>
    <ScalarVariable name="dampingModel" valueReference="33" description="Mesh damping: 0 constant zeta, 1 EHL with pitch-point radii (LK2011 eq. 11), 2 EHL full (LK2011 eq. 10)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="zetaConstant" valueReference="34" description="Damping ratio used when dampingModel = 0: the whole mesh damping (film, bearings, structure; zetaAdditional is not added)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="stiffnessModel" valueReference="35" description="Tooth-pair stiffness: 0 potential energy method on the rack-generated tooth (beam, body, Weber contact, coupled teeth), 1 ISO 6336-1 method B, 2 the simple potential energy method (radial root flank, linear Hertz)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tipRelief1" valueReference="36" description="Tip relief of the pinion at the tip, along the LOA (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0.0" max="0.005" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tipReliefStart1" valueReference="37" description="Pinion roll angle at which the pinion tip relief starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tipReliefShape1" valueReference="38" description="Shape of the pinion tip relief: 0 linear, 1 parabolic" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tipRelief2" valueReference="39" description="Tip relief of the gear at the tip, along the LOA (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0.0" max="0.005" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tipReliefStart2" valueReference="40" description="Gear roll angle at which the gear tip relief starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tipReliefShape2" valueReference="41" description="Shape of the gear tip relief: 0 linear, 1 parabolic" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rootRelief1" valueReference="42" description="Root relief of the pinion at the SAP, along the LOA (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0.0" max="0.005" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rootReliefStart1" valueReference="43" description="Pinion roll angle at which the pinion root relief starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rootReliefShape1" valueReference="44" description="Shape of the pinion root relief: 0 linear, 1 parabolic" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rootRelief2" valueReference="45" description="Root relief of the gear at the SAP, along the LOA (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0.0" max="0.005" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rootReliefStart2" valueReference="46" description="Gear roll angle at which the gear root relief starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rootReliefShape2" valueReference="47" description="Shape of the gear root relief: 0 linear, 1 parabolic" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitchError1" valueReference="48" description="Amplitude of a sinusoidal adjacent-pitch error of the pinion (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-0.001" max="0.001" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitchError2" valueReference="49" description="Amplitude of a sinusoidal adjacent-pitch error of the gear (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-0.001" max="0.001" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eyringForm" valueReference="50" description="Eyring effective viscosity: 0 eta/cosh(tau/tau0) (tangent), 1 secant" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ehlNodes" valueReference="51" description="Number of EHL grid nodes per contact" causality="parameter" variability="fixed" initial="exact">
      <Integer min="17" max="1025" start="129"/>
    </ScalarVariable>
    <ScalarVariable name="meshSamples" valueReference="52" description="Samples of the mesh-cycle tables over one base pitch" causality="parameter" variability="fixed" initial="exact">
      <Integer min="8" max="10000" start="400"/>
    </ScalarVariable>
    <ScalarVariable name="maxStepMeshFraction" valueReference="53" description="Largest internal integrator step as a fraction of the mesh period" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-4" max="1.0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="profileSlopeError1" valueReference="54" description="Profile slope deviation f_Halpha of every pinion tooth (ISO 1328-1): linear in the roll angle over the active profile, + = more material at the tip (0 = none; |value| &lt;= 0.05 module)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-0.005" max="0.005" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="profileSlopeError2" valueReference="55" description="Profile slope deviation f_Halpha of every gear tooth (ISO 1328-1): linear in the roll angle over the active profile, + = more material at the tip (0 = none; |value| &lt;= 0.05 module)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-0.005" max="0.005" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="driveMode" valueReference="56" description="Pinion drive: 0 the torque T1 (co-simulation: motor and load set the speeds), 1 held near referenceSpeed: T1 + a torsional spring-damper to the reference (driveFrequency, driveDampingRatio) on the pair&apos;s rigid-body speed, which the mesh force does not act on" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="driveFrequency" valueReference="57" description="Natural frequency f_d of the speed-held drive with the rigid pair, k_d = J_eff (2 pi f_d)^2 with J_eff = J1 + J2 (z1/z2)^2; keep it far below the mesh frequency and the mesh natural frequency (default 20 Hz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.01" max="10000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="driveDampingRatio" valueReference="58" description="Damping ratio zeta_d of the speed-held drive with the rigid pair, c_d = 2 zeta_d J_eff 2 pi f_d (default 1/sqrt(2))" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="10.0" start="0.7071067811865476"/>
    </ScalarVariable>
    <ScalarVariable name="loadMode" valueReference="59" description="Gear load: 0 the torque T2, 1 a torsional shaft (shaftStiffness, shaftDamping) from the gear to the flange given by the inputs flangeAngle and flangeSpeed; the shaft torque is the output loadTorque; at the start the shaft carries T2" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shaftStiffness" valueReference="60" description="Torsional stiffness k_s of the gear&apos;s shaft (loadMode 1); default a 30 mm x 200 mm steel shaft, G pi d^4/(32 L)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.01" max="1e11" start="31808.62561759665"/>
    </ScalarVariable>
    <ScalarVariable name="shaftDamping" valueReference="61" description="Torsional damping c_s of the gear&apos;s shaft (loadMode 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1e9" start="1.26"/>
    </ScalarVariable>
    <ScalarVariable name="toolTipRadius1" valueReference="62" description="Tip radius of the rack cutter of the pinion (trochoid fillet, form circle); 0 = 0.38 module (ISO 53 A), or the full round where that does not fit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="toolTipRadius2" valueReference="63" description="Tip radius of the rack cutter of the gear (trochoid fillet, form circle); 0 = 0.38 module (ISO 53 A), or the full round where that does not fit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boreCondition" valueReference="64" description="Body term of stiffnessModel 0: 0 bore fixed (web torsion in the mesh compliance), 1 deflection against the rim (web torsion left to the host)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="viscosityModel" valueReference="65" description="Pressure-viscosity law: 0 two-slope LK2011 eq. (5), 1 Barus, 2 Roelands with its temperature term, 3 measured table (viscosityTable)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="viscosityTable" valueReference="66" description="Measured viscosity table for viscosityModel = 3: path of a CSV file with the header temperature_K,pressure_Pa,viscosity_Pa_s (PCHIP in pressure, linear in temperature, of ln eta); a relative path or file: URI is looked up in the FMU&apos;s resources folder first, then in the working directory; read once per initialization and kept in the FMU state" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="barusAlpha" valueReference="67" description="Barus pressure-viscosity coefficient for viscosityModel = 1 (default: alpha1 in use)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/Pa" displayUnit="1/GPa" min="0.0" max="1e-7" start="1.56e-8"/>
    </ScalarVariable>
    <ScalarVariable name="roelandsZ" valueReference="68" description="Roelands pressure-viscosity index Z for viscosityModel = 2 (default: the ATF&apos;s alpha1 at 50 degC)" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.5" start="0.542"/>
    </ScalarVariable>
    <ScalarVariable name="roelandsS0" valueReference="69" description="Roelands temperature-viscosity index S0 for viscosityModel = 2 (default: fit to the ATF&apos;s eta0 at 25/75 degC)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="5.0" start="1.107"/>
    </ScalarVariable>
    <ScalarVariable name="roelandsReferenceTemperature" valueReference="70" description="Temperature at which the Roelands fluid has roelandsReferenceViscosity (viscosityModel = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" displayUnit="degC" max="1000.0" start="323.15"/>
    </ScalarVariable>
    <ScalarVariable name="roelandsReferenceViscosity" valueReference="71" description="Ambient viscosity of the Roelands fluid at roelandsReferenceTemperature (viscosityModel = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" max="100000.0" start="0.0178"/>
    </ScalarVariable>
    <ScalarVariable name="speedMin" valueReference="72" description="Lowest pinion speed of the EHL operating map; 0 = 0.25 x nominalSpeed (widened to include nominalSpeed; below it the map&apos;s edge is used)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speedMax" valueReference="73" description="Highest pinion speed of the EHL operating map; 0 = 2 x nominalSpeed (widened to include nominalSpeed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="torqueMin" valueReference="74" description="Lowest pinion torque abs(T1) of the EHL operating map; 0 = 0.15 x abs(T1) (widened to include the start value of T1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1e7" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="torqueMax" valueReference="75" description="Highest pinion torque abs(T1) of the EHL operating map; 0 = 1.5 x abs(T1) (widened to include the start value of T1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1e7" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="oilTemperatureMin" valueReference="76" description="Lowest oil temperature of the EHL operating map; 0 = oilTemperature - 25 K within the lubricant data (widened to include the start value of oilTemperature)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" displayUnit="degC" min="0.0" max="673.15" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="oilTemperatureMax" valueReference="77" description="Highest oil temperature of the EHL operating map; 0 = oilTemperature + 25 K within the lubricant data (widened to include the start value of oilTemperature)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" displayUnit="degC" min="0.0" max="673.15" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dampingLoad" valueReference="78" description="Pair loads of the EHL damping look-up: 0 the quasi-static pair loads at the current torque T1 (LK2011), 1 each pair&apos;s share of the instantaneous dynamic mesh force" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="zetaAdditional" valueReference="79" description="Damping ratio on the line of action added to the EHL damping (dampingModel 1, 2) for bearings and structure (c = 2 zeta sqrt(k_m m_e) at the start values); 0 = the film alone; not added to dampingModel 0, whose zetaConstant is the whole mesh damping" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="profileShift1" valueReference="80" description="Profile shift coefficient x1 of the pinion (ISO 21771); with the basic rack it gives the derived tip and root diameters, tooth thickness and centre distance" causality="parameter" variability="fixed" initial="exact">
      <Real min="-3.0" max="3.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="profileShift2" valueReference="81" description="Profile shift coefficient x2 of the gear (ISO 21771); with the basic rack it gives the derived tip and root diameters, tooth thickness and centre distance" causality="parameter" variability="fixed" initial="exact">
      <Real min="-3.0" max="3.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="addendumCoefficient" valueReference="82" description="Addendum coefficient h_aP* of the basic rack (ISO 53: 1); derived tip diameter d + 2 m (h_aP* + x) + 2 k m" causality="parameter" variability="fixed" initial="exact">
      <Real max="3.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="dedendumCoefficient" valueReference="83" description="Dedendum coefficient h_fP* of the basic rack: derived root diameter d - 2 m (h_fP* - x). The start value 1.667 is the LK2011 example&apos;s (its 140 mm root at m 3 mm); ISO 53 profiles A, B, C have 1.25 and D 1.4: set your tool&apos;s value" causality="parameter" variability="fixed" initial="exact">
      <Real max="3.0" start="1.6666666666666634"/>
    </ScalarVariable>
    <ScalarVariable name="toothThicknessAllowance1" valueReference="84" description="Tooth thickness allowance of the pinion: the thinning of each tooth at the reference circle that gives the backlash; 0 (the start value) = 0.0241 module, the LK2011 example&apos;s 72 um (its 4.64 mm teeth), which scales with the module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-0.01" max="0.01" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="toothThicknessAllowance2" valueReference="85" description="Tooth thickness allowance of the gear: the thinning of each tooth at the reference circle that gives the backlash; 0 (the start value) = 0.0241 module, the LK2011 example&apos;s 72 um (its 4.64 mm teeth), which scales with the module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-0.01" max="0.01" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="roughness1" valueReference="86" description="RMS roughness Rq of the pinion flanks; 0 (both flanks) = smooth surfaces (LK2011); with roughness the asperities share the load with the film (Greenwood-Tripp, Johnson-Greenwood-Poon load sharing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0.0" max="1e-5" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="roughness2" valueReference="87" description="RMS roughness Rq of the gear flanks; 0 (both flanks) = smooth surfaces (LK2011)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0.0" max="1e-5" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boundaryFriction" valueReference="88" description="Friction coefficient of the asperity contacts (boundary friction on the load the asperities carry)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="asperityEtaBetaSigma" valueReference="89" description="Greenwood-Tripp roughness parameter eta beta sigma (asperity density x summit radius x composite roughness); default 0.04 for ground steel" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.04"/>
    </ScalarVariable>
    <ScalarVariable name="asperitySigmaOverBeta" valueReference="90" description="Greenwood-Tripp ratio sigma/beta of the composite roughness to the asperity summit radius; default 0.001" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-5" max="0.1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="eyringStressLaw" valueReference="91" description="Eyring reference stress: 0 the constant tau0, 1 the pressure-dependent law of Li and Kahraman (Tribol. Trans. 53, 2010): tau0 = tau0a + (tau_e/2)(1 + tanh(Theta (2p/(ps+pe) - 1))), tau_e = tau0a + kappa (pe - ps), Theta = kappa (pe - ps)/tau_e" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau0Ambient" valueReference="92" description="tau0a of the pressure-dependent Eyring stress (eyringStressLaw 1); published 5 MPa for a 75W90 gear oil" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="MPa" min="100000.0" max="1e8" start="5000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau0PressureSlope" valueReference="93" description="kappa, the slope d tau0/dp of the pressure-dependent Eyring stress (eyringStressLaw 1); published 0.035" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.035"/>
    </ScalarVariable>
    <ScalarVariable name="tau0PressureStart" valueReference="94" description="ps of the pressure-dependent Eyring stress (eyringStressLaw 1); published 0.5 GPa" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="GPa" min="0.0" max="1e10" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="tau0PressureEnd" valueReference="95" description="pe of the pressure-dependent Eyring stress (eyringStressLaw 1), &gt; ps; published 3.5 GPa" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="GPa" max="1e10" start="3.5e9"/>
    </ScalarVariable>
    <ScalarVariable name="contactRatio" valueReference="96" description="Transverse contact ratio" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="basePitch" valueReference="97" description="Base pitch" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="backlash" valueReference="98" description="Backlash 2b along the line of action" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="pitchHertzPressure" valueReference="99" description="Hertzian pressure at the pitch point at the nominal torque, single-pair zone" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="meanMeshStiffness" valueReference="100" description="Mean mesh stiffness k_m over one mesh cycle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" displayUnit="N/um"/>
    </ScalarVariable>
    <ScalarVariable name="equivalentMass" valueReference="101" description="Equivalent mass m_e of the pair along the line of action" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="naturalFrequency" valueReference="102" description="Natural frequency sqrt(k_m/m_e)/(2 pi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="zetaMean" valueReference="103" description="Mean damping ratio over one mesh cycle at the start values (nominalSpeed, T1, oilTemperature), zetaAdditional included" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="zetaMax" valueReference="104" description="Largest damping ratio over one mesh cycle at the nominal operating point" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="zetaMin" valueReference="105" description="Smallest damping ratio over one mesh cycle at the nominal operating point" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inertia1" valueReference="106" description="Polar inertia of the pinion in use: J1 if set (&gt; 0), else calculated from the geometry (steel disk from the bore to the standard pitch circle m z1, face width)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="inertia2" valueReference="107" description="Polar inertia of the gear in use: J2 if set (&gt; 0), else calculated from the geometry (steel disk from the bore to the standard pitch circle m z2, face width)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="driveStiffness" valueReference="108" description="Spring k_d of the speed-held drive, J_eff (2 pi driveFrequency)^2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="driveDamping" valueReference="109" description="Damper c_d of the speed-held drive, 2 driveDampingRatio J_eff 2 pi driveFrequency" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="tipDiameter1" valueReference="110" description="Tip diameter of the pinion in use: outsideDiameter1 if set, else derived from the basic rack, d1 + 2 m (addendumCoefficient + profileShift1) + 2 k m (tip shortening k m &lt;= 0 keeping the bottom clearance, tipAlteration)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tipDiameter2" valueReference="111" description="Tip diameter of the gear in use: outsideDiameter2 if set, else derived from the basic rack, d2 + 2 m (addendumCoefficient + profileShift2) + 2 k m (tip shortening k m &lt;= 0 keeping the bottom clearance, tipAlteration)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="rootDiameterInUse1" valueReference="112" description="Root diameter of the pinion in use: rootDiameter1 if set, else d1 - 2 m (dedendumCoefficient - profileShift1)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="rootDiameterInUse2" valueReference="113" description="Root diameter of the gear in use: rootDiameter2 if set, else d2 - 2 m (dedendumCoefficient - profileShift2)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="toothThicknessInUse1" valueReference="114" description="Circular tooth thickness of the pinion at the reference circle in use: toothThickness1 if set, else m (pi/2 + 2 profileShift1 tan(alpha)) - toothThicknessAllowance1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="toothThicknessInUse2" valueReference="115" description="Circular tooth thickness of the gear at the reference circle in use: toothThickness2 if set, else m (pi/2 + 2 profileShift2 tan(alpha)) - toothThicknessAllowance2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="centerDistanceInUse" valueReference="116" description="Centre distance in use: centerDistance if set, else the zero-backlash centre distance of the profile shifts, m (z1 + z2)/2 cos(alpha)/cos(alpha_w) with inv(alpha_w) = inv(alpha) + 2 tan(alpha) (x1 + x2)/(z1 + z2)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="workingPressureAngle" valueReference="117" description="Working pressure angle alpha_w at the centre distance in use, cos(alpha_w) = (r_b1 + r_b2)/a" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tipAlteration" valueReference="118" description="Tip alteration k m of the derived tips: a - m (z1 + z2)/2 - (x1 + x2) m when negative (the tip shortening that keeps the basic rack&apos;s bottom clearance), else 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="referenceDiameter1" valueReference="119" description="Reference diameter of the pinion, z1 m" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="referenceDiameter2" valueReference="120" description="Reference diameter of the gear, z2 m" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="baseDiameter1" valueReference="121" description="Base diameter of the pinion, z1 m cos(alpha)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="baseDiameter2" valueReference="122" description="Base diameter of the gear, z2 m cos(alpha)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tipThickness1" valueReference="123" description="Tooth thickness of the pinion at its tip circle (a warning below 0.2 module)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tipThickness2" valueReference="124" description="Tooth thickness of the gear at its tip circle (a warning below 0.2 module)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="formDiameter1" valueReference="125" description="Form diameter of the pinion: where the involute generated by the rack cutter (toolTipRadius1) starts" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="formDiameter2" valueReference="126" description="Form diameter of the gear: where the involute generated by the rack cutter (toolTipRadius2) starts" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="spanTeeth1" valueReference="127" description="Number of teeth k of the span measurement of the pinion (ISO 21771: anvils touching at the diameter d1 + 2 x1 m)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="spanTeeth2" valueReference="128" description="Number of teeth k of the span measurement of the gear (ISO 21771: anvils touching at the diameter d2 + 2 x2 m)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="spanMeasurement1" valueReference="129" description="Span measurement (base tangent length) W_k of the pinion over spanTeeth1 teeth, with the tooth thickness in use: (k - 1) pi m cos(alpha) + d_b1 (s1/d1 + inv(alpha))" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="spanMeasurement2" valueReference="130" description="Span measurement (base tangent length) W_k of the gear over spanTeeth2 teeth, with the tooth thickness in use: (k - 1) pi m cos(alpha) + d_b2 (s2/d2 + inv(alpha))" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="stableCommunicationStep" valueReference="131" description="Largest communication step at which the explicit coupling of the gear&apos;s shaft (loadMode 1: flangeAngle, flangeSpeed in, loadTorque out) stays stable, 2 shaftDamping / shaftStiffness (a far-end inertia of at least 0.1 of this pair&apos;s at the gear and a shaft damping ratio up to 0.1; docs/drivetrain.md)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s" displayUnit="ms"/>
    </ScalarVariable>
    <ScalarVariable name="omega1" valueReference="132" description="Absolute speed of the pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="omega2" valueReference="133" description="Absolute speed of the gear" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="theta1" valueReference="134" description="Alternating rotation of the pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta2" valueReference="135" description="Alternating rotation of the gear" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="dte" valueReference="136" description="Dynamic transmission error r1 theta1 - r2 theta2 along the line of action, with the backlash offset: b + ste + meshDeflection in drive-side contact (loadedTransmissionError removes b)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="meshDeflection" valueReference="137" description="Mesh deflection delta of LK2011 eq. (2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="meshForce" valueReference="138" description="Dynamic mesh force along the line of action (spring + damper)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="meshStiffness" valueReference="139" description="Mesh stiffness k(t)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" displayUnit="N/um"/>
    </ScalarVariable>
    <ScalarVariable name="ste" valueReference="140" description="Unloaded geometric static transmission error e(t) of the profiles along the line of action (tip and root relief, pitch and profile errors; 0 for unmodified teeth); the loaded error is loadedTransmissionError" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="meshDamping" valueReference="141" description="Mesh damping, the sum of D_n(t) over the pairs in contact (EHL models: from the operating map at the current operating point), plus the zetaAdditional dashpot as its eq. (14) equivalent" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="zeta" valueReference="142" description="Damping ratio of LK2011 eq. (14) at the current operating point, plus zetaAdditional" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="rollAngle" valueReference="143" description="Pinion roll angle of the current mesh position" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="toothPairs" valueReference="144" description="Number of tooth pairs in contact" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="contactState" valueReference="145" description="Contact state: 1 drive side, 0 separated, -1 back side" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="frictionForce" valueReference="146" description="Sum of the friction forces of the pairs in contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="meshPowerLoss" valueReference="147" description="Power dissipated in the mesh" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="centralFilm" valueReference="148" description="Central film thickness of the most loaded pair" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="maxEffectiveViscosity" valueReference="149" description="Largest effective viscosity over the pairs in contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <ScalarVariable name="phi1" valueReference="150" description="Absolute rotation angle of the pinion since the start (0 at the start)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="phi2" valueReference="151" description="Absolute rotation angle of the gear since the start (0 at the start)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="angularAcceleration1" valueReference="152" description="Angular acceleration of the pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="angularAcceleration2" valueReference="153" description="Angular acceleration of the gear" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="driveTorque" valueReference="154" description="Torque applied to the pinion: T1 (driveMode 0), or T1 plus the speed-held drive&apos;s spring-damper torque (driveMode 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="loadTorque" valueReference="155" description="Load torque on the gear: T2 (loadMode 0), or the shaft torque (loadMode 1), the next stage&apos;s T1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="peakMeshForce" valueReference="156" description="Largest |meshForce| since the start, over every internal step (compare with the tooth-strength limit of the overload log)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="overload" valueReference="157" description="1 while the last step was overloaded (mesh force or input torque beyond the tooth strength: pitch Hertz pressure 2.5 GPa), else 0; information, not an error" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="overloadCount" valueReference="158" description="Number of overload episodes (runs of overloaded steps) since the start" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="driveWork" valueReference="159" description="Work of driveTorque on the pinion since the start (its change over a window / the window = the exact mean input power)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="loadWork" valueReference="160" description="Work of loadTorque on the gear since the start (the exact mean output power over a window, as driveWork)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="meshLossEnergy" valueReference="161" description="Energy dissipated in the mesh since the start, the integral of meshPowerLoss" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="filmParameter" valueReference="162" description="Film parameter lambda = central film / composite roughness sqrt(roughness1^2 + roughness2^2) at the most loaded contact (1000 for smooth flanks and while the teeth are apart)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="asperityLoadShare" valueReference="163" description="Share of the mesh normal force carried by asperity contact (Greenwood-Tripp load sharing; 0 for smooth flanks)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="frictionCoefficient" valueReference="164" description="Mesh friction force / mesh normal force: sum over the pairs of abs(F_sn) (film and boundary friction) over the sum of their normal loads" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="loadedTransmissionError" valueReference="165" description="Loaded transmission error along the line of action, dte - b: 0 where the drive flanks of rigid, unmodified teeth touch; positive when the gear lags the pinion (the mesh deflection plus ste in drive-side contact); in back-side contact the backlash 2b less the deflection, negative" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="97" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="98" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="99" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="100" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="101" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="102" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="103" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="104" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="105" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="106" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="107" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="108" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="109" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="110" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="111" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="112" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="113" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="114" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="115" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="116" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="117" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="118" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="119" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="120" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="121" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="122" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="123" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="124" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="125" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="126" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="127" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="128" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="129" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="130" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="131" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="132" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="133" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="134" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="135" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="136" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="137" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="138" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="139" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="140" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="141" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="142" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="143" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="144" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="145" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="146" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="147" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="148" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="149" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="150" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="151" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="152" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="153" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="154" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="155" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="156" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="157" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="158" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="159" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="160" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="161" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="162" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="163" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="164" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="165" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="166" dependencies="1 2" dependenciesKind="dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

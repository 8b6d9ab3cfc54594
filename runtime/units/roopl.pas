{ The roopl unit: the Robot Object-Oriented Pascal Library of Zielinski (1992), Fig. 3 and
  Fig. 4 of the paper, with the meanings of SPEC section 4. The interface is exactly the
  paper's; the implementation keeps the data in Pascal (a frame's location^ is the matrix a
  program reads and writes) and leaves the arithmetic and the controller link to C++ routines
  of the runtime (runtime/src/roopl: Eigen for the algebra, the link Session for the robot),
  declared below with external 'roopl::rt::Name'.
  Lengths are millimetres, angles radians; frames are Trans * Rz(fi) * Ry(theta) * Rz(psi). }
unit roopl;

interface

{$I roopl_interface.inc}

implementation

{ The runtime's routines (runtime/src/roopl/roopl_rt.hpp). Matrices go by pointer: the C++
  side works on the Pascal matrix in place. }
procedure rt_NewMatrix(var M: MatrixPtr); external 'roopl::rt::NewMatrix';
procedure rt_SetEuler(M: MatrixPtr; px, py, pz, fi, theta, psi: real);
  external 'roopl::rt::SetEuler';
procedure rt_ToEuler(M: MatrixPtr; var px, py, pz, fi, theta, psi: real);
  external 'roopl::rt::ToEuler';
procedure rt_Invert(M: MatrixPtr); external 'roopl::rt::Invert';
procedure rt_LeftMultiply(M, F: MatrixPtr); external 'roopl::rt::LeftMultiply';
procedure rt_RightMultiply(M, F: MatrixPtr); external 'roopl::rt::RightMultiply';
function rt_Equal(A, B: MatrixPtr): boolean; external 'roopl::rt::Equal';
procedure rt_WriteLocation(var f: text; M: MatrixPtr); external 'roopl::rt::WriteLocation';
procedure rt_InitRobot(A6T: MatrixPtr; var Err: byte); external 'roopl::rt::InitRobot';
procedure rt_QuitRobot(A6T: MatrixPtr; var Err: byte); external 'roopl::rt::QuitRobot';
procedure rt_AttractPumaTool(Target, A6T: MatrixPtr; Motion, SensorLSB: byte; var Err: byte;
  var Reading: integer); external 'roopl::rt::AttractPumaTool';
function rt_GetSensorData(SensorLSB: byte; var Err: byte): byte;
  external 'roopl::rt::GetSensorData';
procedure rt_Grasp(var Err: byte); external 'roopl::rt::Grasp';
procedure rt_Release(var Err: byte); external 'roopl::rt::Release';
function rt_ErrorText(Code: byte): string; external 'roopl::rt::ErrorText';

{ A frame used before Create (or after Destroy) has no matrix: stop with TP's run-time
  error 204 (invalid pointer operation) rather than touch memory that is not there. }
procedure Need(M: MatrixPtr);
begin
  if M = nil then
    RunError(204);
end;

{ frame }

constructor frame.Create(px, py, pz, fi, theta, psi: real);
begin
  rt_NewMatrix(location); { New(location), without clearing what SetEuler fills }
  rt_SetEuler(location, px, py, pz, fi, theta, psi);
end;

destructor frame.Destroy;
begin
  if location <> nil then
    Dispose(location);
  location := nil;
end;

procedure frame.Copy(F: frame);
begin
  Need(location);
  Need(F.location);
  location^ := F.location^;
end;

procedure frame.Invert;
begin
  Need(location);
  rt_Invert(location);
end;

procedure frame.LeftMultiply(F: frame);
begin
  Need(location);
  Need(F.location);
  rt_LeftMultiply(location, F.location);
end;

procedure frame.RightMultiply(F: frame);
begin
  Need(location);
  Need(F.location);
  rt_RightMultiply(location, F.location);
end;

function frame.Equal(F: frame): boolean;
begin
  Need(location);
  Need(F.location);
  Equal := rt_Equal(location, F.location);
end;

procedure frame.WriteLocation;
begin
  Need(location);
  rt_WriteLocation(Output, location);
end;

{ segment }

constructor segment.Create(px, py, pz, fi, theta, psi: real; SegMotion: MotionType;
  Sens_LSB: byte);
begin
  frame.Create(px, py, pz, fi, theta, psi);
  motion := SegMotion;
  Sensor_LSB := Sens_LSB;
  Sensor_reading := 0;
  Error := 0;
end;

destructor segment.Destroy;
begin
  frame.Destroy;
end;

procedure segment.AttractPumaTool(A6T: frame);
begin
  Need(location);
  Need(A6T.location);
  rt_AttractPumaTool(location, A6T.location, Ord(motion), Sensor_LSB, Error, Sensor_reading);
end;

function segment.SensorData: byte;
begin
  SensorData := Lo(Sensor_reading);
end;

function segment.ErrorOccurred: boolean;
begin
  ErrorOccurred := Error <> 0;
end;

procedure segment.WriteError;
begin
  Writeln('Error ', Error, ': ', rt_ErrorText(Error));
end;

function segment.SegmentType: MotionType;
begin
  SegmentType := motion;
end;

procedure segment.Homogeneous_to_Euler(var px, py, pz, fi, theta, psi: real);
begin
  Need(location);
  rt_ToEuler(location, px, py, pz, fi, theta, psi);
end;

procedure segment.Copy(S: segment);
begin
  frame.Copy(S);
  motion := S.motion;
  Sensor_LSB := S.Sensor_LSB;
  Sensor_reading := S.Sensor_reading;
  Error := S.Error;
end;

procedure segment.SetLocation(px, py, pz, fi, theta, psi: real);
begin
  Need(location);
  rt_SetEuler(location, px, py, pz, fi, theta, psi);
end;

procedure segment.InitRobot(A6T: frame);
begin
  Need(A6T.location);
  rt_InitRobot(A6T.location, Error);
end;

procedure segment.QuitRobot(A6T: frame);
begin
  Need(A6T.location);
  rt_QuitRobot(A6T.location, Error);
end;

function segment.GetSensorData: byte;
var
  b: byte;
begin
  b := rt_GetSensorData(Sensor_LSB, Error);
  if Error = 0 then
    Sensor_reading := b;
  GetSensorData := b;
end;

function segment.SensorNumber: byte;
begin
  SensorNumber := Sensor_LSB;
end;

procedure segment.SetSegmentType(m: MotionType);
begin
  motion := m;
end;

procedure segment.SetSensorNumber(sn: byte);
begin
  Sensor_LSB := sn;
end;

{ The gripper }

procedure Grasp(var Err: byte);
begin
  rt_Grasp(Err);
end;

procedure Release(var Err: byte);
begin
  rt_Release(Err);
end;

end.

// The C++ side of the roopl unit (runtime/units/roopl.pas): the routines its methods call
// through `external 'roopl::rt::Name'`. Each is declared here with exactly the C++ signature
// roopc gives the Pascal heading in roopl.pas (docs/codegen.md, "External routines"), so the
// translated unit and these definitions meet at link time. No Eigen in this header: the
// translated program never includes it; the work is in frames.cpp (Eigen) and robot.cpp (the
// controller link).
#pragma once

#include <roopl/pascal.hpp>

namespace roopl::rt {

// The unit's `matrix` (array[1..4, 1..4] of real), row-major; `MatrixPtr` is Matrix*. In TP's
// data layout (the default) its elements are 6-byte reals (pas::Real48); in the native layout
// ({$ROOPL NATIVELAYOUT}, roopc --native-layout) doubles. Every routine that takes a matrix
// exists for all three (overloads), so one archive serves programs of either layout. Scalar
// parameters have C++'s natural types, as for every external routine (docs/codegen.md).
using Matrix = pas::Array<pas::Array<pas::Real48, 1, 4>, 1, 4>;
using NativeMatrix = pas::Array<pas::Array<pas::real, 1, 4>, 1, 4>;
// In TP's layout, a program that never sees a matrix's bytes (no `file of matrix`, no Move,
// no SizeOf, ...: docs/codegen.md, "Data layout") holds its elements as pas::RoundedReal,
// doubles already rounded to the 6-byte real, which Eigen reads in place.
using HeldMatrix = pas::Array<pas::Array<pas::RoundedReal, 1, 4>, 1, 4>;

// --- frame algebra (frames.cpp), on the Pascal matrices ---
// New(M) as TP does it, without clearing: a frame's Create fills every element at once. The
// unit's Destroy gives it back with Dispose (delete).
void NewMatrix(Matrix *&M);
void NewMatrix(NativeMatrix *&M);
void NewMatrix(HeldMatrix *&M);
// M := Trans(px,py,pz) * Rz(fi) * Ry(theta) * Rz(psi)   (mm, radians; Paul's Z-Y-Z).
void SetEuler(Matrix *M, pas::real px, pas::real py, pas::real pz, pas::real fi,
              pas::real theta, pas::real psi);
void SetEuler(NativeMatrix *M, pas::real px, pas::real py, pas::real pz, pas::real fi,
              pas::real theta, pas::real psi);
void SetEuler(HeldMatrix *M, pas::real px, pas::real py, pas::real pz, pas::real fi,
              pas::real theta, pas::real psi);
// The inverse of SetEuler: theta in [0, pi]; fi = 0 where sin(theta) is 0.
void ToEuler(Matrix *M, pas::real &px, pas::real &py, pas::real &pz, pas::real &fi,
             pas::real &theta, pas::real &psi);
void ToEuler(NativeMatrix *M, pas::real &px, pas::real &py, pas::real &pz, pas::real &fi,
             pas::real &theta, pas::real &psi);
void ToEuler(HeldMatrix *M, pas::real &px, pas::real &py, pas::real &pz, pas::real &fi,
             pas::real &theta, pas::real &psi);
// M := rigid inverse of M (rotation transposed, translation rotated back and negated).
void Invert(Matrix *M);
void Invert(NativeMatrix *M);
void Invert(HeldMatrix *M);
// M := F * M.
void LeftMultiply(Matrix *M, Matrix *F);
void LeftMultiply(NativeMatrix *M, NativeMatrix *F);
void LeftMultiply(HeldMatrix *M, HeldMatrix *F);
// M := M * F.
void RightMultiply(Matrix *M, Matrix *F);
void RightMultiply(NativeMatrix *M, NativeMatrix *F);
void RightMultiply(HeldMatrix *M, HeldMatrix *F);
// Every element of A within 1e-6 of B's.
bool Equal(Matrix *A, Matrix *B);
bool Equal(NativeMatrix *A, NativeMatrix *B);
bool Equal(HeldMatrix *A, HeldMatrix *B);
// Four lines, each row's elements as Write(x:10:4) writes them, |x| < 0.00005 shown as 0.
void WriteLocation(pas::Text &f, Matrix *M);
void WriteLocation(pas::Text &f, NativeMatrix *M);
void WriteLocation(pas::Text &f, HeldMatrix *M);

// --- the robot (robot.cpp), through the controller link's one Session per program ---
// Every routine stores a SPEC section 4 error code (0..7) in `err`.
void InitRobot(Matrix *A6T, pas::byte &err);
void InitRobot(NativeMatrix *A6T, pas::byte &err);
void InitRobot(HeldMatrix *A6T, pas::byte &err);
void QuitRobot(Matrix *A6T, pas::byte &err);
void QuitRobot(NativeMatrix *A6T, pas::byte &err);
void QuitRobot(HeldMatrix *A6T, pas::byte &err);
// Moves the tool frame A6T onto `target` with motion type `motion` (MotionType's ordinal);
// a WithSensors motion stores the sensor byte in `reading`.
void AttractPumaTool(Matrix *target, Matrix *A6T, pas::byte motion, pas::byte sensor_lsb,
                     pas::byte &err, pas::integer &reading);
void AttractPumaTool(NativeMatrix *target, NativeMatrix *A6T, pas::byte motion,
                     pas::byte sensor_lsb, pas::byte &err, pas::integer &reading);
void AttractPumaTool(HeldMatrix *target, HeldMatrix *A6T, pas::byte motion,
                     pas::byte sensor_lsb, pas::byte &err, pas::integer &reading);
// A fresh byte from inputs sensor_lsb .. sensor_lsb + 7 (0 when err is not 0).
pas::byte GetSensorData(pas::byte sensor_lsb, pas::byte &err);
void Grasp(pas::byte &err);
void Release(pas::byte &err);
// `Error N: TEXT` without N: the text of a code.
pas::string ErrorText(pas::byte code);

} // namespace roopl::rt

// objectsunit: translated from objects_unit.pas by roopc. Edit the Pascal source, not this file.
#include <roopl/pascal.hpp>
#include "objects.hpp"

#line 1 "objects_unit.pas"
namespace objectsunit {

#line 9 "objects_unit.pas"
struct TTask;
using PTask = TTask *;
#line 10 "objects_unit.pas"
struct TTask : objects::TObject {
  objects::PString Title;
  pas::Packed<pas::integer> Hours;
  bool Init(pas::string ATitle, pas::integer AHours); // constructor
  bool Load(objects::TStream &S); // constructor
  void Store(objects::TStream &S);
  void Done() override; // destructor
  // TObject.Init (unit Objects) zero-fills every field, as TP's does
  void ZeroFields_() override {
    objects::TObject::ZeroFields_();
    Title = decltype(Title){};
    Hours = decltype(Hours){};
  }
};

#line 20 "objects_unit.pas"
objects::TStreamRec RTask = {.ObjType = 1200, .VmtLink = pas::VmtOfs<TTask, objects::TObject>(), .Load = pas::CodeOf<TTask, objects::TObject, &TTask::Load>(), .Store = pas::CodeOf<TTask, objects::TObject, &TTask::Store>()};
#line 26 "objects_unit.pas"
bool TTask::Init(pas::string ATitle, pas::integer AHours) {
  bool Init_result = true; // false after Fail
  objects::TObject::Init();
  Title = objects::NewStr(ATitle);
  Hours = AHours;
  return Init_result;
}

#line 33 "objects_unit.pas"
bool TTask::Load(objects::TStream &S) {
  bool Load_result = true; // false after Fail
  Title = S.ReadStr();
  S.Read(Hours, 2);
  return Load_result;
}

#line 39 "objects_unit.pas"
void TTask::Store(objects::TStream &S) {
#line 41 "objects_unit.pas"
  S.WriteStr(Title);
  S.Write(Hours, 2);
}

void TTask::Done() {
#line 47 "objects_unit.pas"
  objects::DisposeStr(Title);
  objects::TObject::Done();
}

void Report(objects::PCollection Tasks, pas::integer Limit) {
#line 53 "objects_unit.pas"
  pas::integer Total{};
  PTask Big{};
#line 56 "objects_unit.pas"
  auto AddUp = [&](PTask T) -> void {
#line 58 "objects_unit.pas"
    pas::Inc(Total, pas::Deref(T)->Hours);
  };
  pas::LocalCode AddUp_far{AddUp}; // @AddUp: its address with this frame
  auto TooBig = [&](PTask T) -> bool {
    bool TooBig_result{};
    TooBig_result = pas::Deref(T)->Hours > Limit;
    return TooBig_result;
  };
  pas::LocalCode TooBig_far{TooBig}; // @TooBig: its address with this frame
  Total = 0;
  Tasks->ForEach(AddUp_far.address());
  Big = static_cast<PTask>(Tasks->FirstThat(TooBig_far.address()));
  pas::Writeln(pas::Output, Total, " hours");
  if (Big != nullptr)
    pas::Writeln(pas::Output, "too big: ", *pas::Deref(pas::Deref(Big)->Title));
}

#line 76 "objects_unit.pas"
objects::PCollection Tasks{};

void main_program() {
  objects::RegisterType(RTask);
  Tasks = pas::Construct(new objects::TCollection(), &objects::TCollection::Init, 4, 4);
  Tasks->Insert(pas::Construct(new TTask(), &TTask::Init, pas::string("design"), 6));
  Tasks->Insert(pas::Construct(new TTask(), &TTask::Init, pas::string("code"), 20));
  Report(Tasks, 10);
  Tasks->Done(), delete Tasks;
}

} // namespace objectsunit

int main(int argc, char **argv) {
  pas::Init(argc, argv);
  objects::initialization();
  objectsunit::main_program();
  pas::Halt(0);
}

// The Checker's variable typecasts of file variables (TP 7): `FileRec(F)` / `TextRec(T)` (the
// Dos unit's records, or a program's own copy of them) and `file(F)` between typed and untyped
// files. TP allows a variable typecast when the sizes agree: a typed or untyped file is a
// FileRec, a text file a TextRec. Here the runtime starts every file variable with a view laid
// out like those records (rt/text.hpp, pas::FileRecView / pas::TextRecView), so the rule is
// the same with the sizes roopc gives the two records; the typecast reinterprets the variable
// (docs/codegen.md, "Files").
#include "sema/checker.hpp"

namespace roopc::sema {

using diag::DiagId;

// TP's FileRec or TextRec as sema lays it out, to compare a typecast's target with.
const Type *Checker::fileViewType(bool text) {
  const Type *&cached = text ? textRecView_ : fileRecView_;
  if (cached)
    return cached;
  auto array = [&](const Type *element, std::int64_t lo, std::int64_t hi) {
    Type *index = types_.make(TypeKind::Subrange);
    index->base = types_.integer(IntKind::Integer);
    index->lo = lo;
    index->hi = hi;
    Type *a = types_.make(TypeKind::Array);
    a->base = element;
    a->index = index;
    return a;
  };
  const Type *word = types_.integer(IntKind::Word);
  const Type *byte = types_.integer(IntKind::Byte);
  const Type *name = array(types_.charType(), 0, 79);
  Type *r = types_.make(TypeKind::Record);
  r->name = text ? "TextRec" : "FileRec";
  auto field = [&](const char *n, const Type *t) { r->fields.push_back(Field{n, t, {}}); };
  field("Handle", word);
  field("Mode", word);
  if (!text) {
    field("RecSize", word);
    field("Private", array(byte, 1, 26));
  } else {
    field("BufSize", word);
    field("Private", word);
    field("BufPos", word);
    field("BufEnd", word);
    const Type *buf = array(types_.charType(), 0, 127);
    Type *bufPtr = types_.make(TypeKind::Pointer);
    bufPtr->base = buf;
    field("BufPtr", bufPtr);
    for (const char *f : {"OpenFunc", "InOutFunc", "FlushFunc", "CloseFunc"})
      field(f, types_.untypedPointer());
  }
  field("UserData", array(byte, 1, 16));
  field("Name", name);
  if (text)
    field("Buffer", array(types_.charType(), 0, 127));
  cached = r;
  return r;
}

// T(x) where T or x is a file type: handled (and the result returned) when either is one.
const Type *Checker::checkFileTypecast(const ast::Expr &callee, const Type *target,
                                       const ast::Expr &arg, ExprInfo &info, bool &handled) {
  const Type *from = infoOf(arg).type;
  const bool fileFrom = from->kind == TypeKind::File || from->kind == TypeKind::Text;
  const bool fileTo = target->kind == TypeKind::File || target->kind == TypeKind::Text;
  handled = fileFrom || (fileTo && from->kind != TypeKind::Void);
  if (!handled)
    return nullptr;
  const ExprInfo &ai = infoOf(arg);
  if (!fileFrom) {
    diags_.Report(callee.loc, DiagId::bad_file_typecast, quote(from), quote(target),
                  "only a file variable can be seen as a file");
    return types_.error();
  }
  if (!ai.assignable && ai.ref != RefKind::Parameter) {
    diags_.Report(callee.loc, DiagId::bad_file_typecast, quote(from), quote(target),
                  "only a variable can be typecast");
    return types_.error();
  }
  const bool text = from->kind == TypeKind::Text;
  bool ok = false;
  std::string why;
  if (fileTo) {
    // file(F), file of T(F): one typed or untyped file seen as another; a text file differs
    ok = (target->kind == TypeKind::Text) == text;
    why = text ? "a text file is a TextRec, other files are FileRecs"
               : "a typed or untyped file is a FileRec, a text file a TextRec";
  } else if (target->kind == TypeKind::Record) {
    auto want = CppLayout(fileViewType(text));
    auto have = CppLayout(target);
    ok = want && have && want->size == have->size;
    if (!ok)
      why = std::string(text ? "a text file is seen as a TextRec" : "a file is seen as a FileRec") +
            " of " + std::to_string(want ? want->size : 0) + " bytes";
  } else {
    why = "a file can be seen as a file, a FileRec or a TextRec";
  }
  if (!ok) {
    diags_.Report(callee.loc, DiagId::bad_file_typecast, quote(from), quote(target), why);
    return types_.error();
  }
  info.ref = RefKind::VarTypecast;
  info.assignable = ai.assignable;
  return target;
}

} // namespace roopc::sema

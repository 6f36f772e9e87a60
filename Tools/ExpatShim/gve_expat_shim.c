/* SPDX-License-Identifier: BSD-3-Clause
 *
 * Preloaded into the ParaView programs the project's scripts start, so that
 * ParaView 5.11 reads .vti/.vtp/.vtu files on current Debian 12.
 *
 * Debian's libexpat1 2.5.0-1+deb12u5 backports "reparse deferral"; VTK 9.2's
 * XML data parser feeds documents in chunks and then fails with "junk after
 * document element". VTK fixed it upstream by switching the deferral off on
 * each parser (XML_SetReparseDeferralEnabled(parser, XML_FALSE)); this shim
 * does the same for every parser the process creates, and does nothing where
 * expat has no such function.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stddef.h>

typedef void* Parser;
typedef unsigned char Bool;

static void disableReparseDeferral(Parser parser)
{
  typedef Bool (*SetFn)(Parser, Bool);
  static SetFn set = NULL;
  static int looked = 0;
  if (!looked)
  {
    set = (SetFn)dlsym(RTLD_NEXT, "XML_SetReparseDeferralEnabled");
    looked = 1;
  }
  if (parser && set)
  {
    set(parser, 0);
  }
}

Parser XML_ParserCreate(const char* encoding)
{
  typedef Parser (*Fn)(const char*);
  static Fn real = NULL;
  if (!real)
  {
    real = (Fn)dlsym(RTLD_NEXT, "XML_ParserCreate");
  }
  Parser p = real ? real(encoding) : NULL;
  disableReparseDeferral(p);
  return p;
}

Parser XML_ParserCreateNS(const char* encoding, char separator)
{
  typedef Parser (*Fn)(const char*, char);
  static Fn real = NULL;
  if (!real)
  {
    real = (Fn)dlsym(RTLD_NEXT, "XML_ParserCreateNS");
  }
  Parser p = real ? real(encoding, separator) : NULL;
  disableReparseDeferral(p);
  return p;
}

Parser XML_ParserCreate_MM(const char* encoding, const void* memsuite, const char* separator)
{
  typedef Parser (*Fn)(const char*, const void*, const char*);
  static Fn real = NULL;
  if (!real)
  {
    real = (Fn)dlsym(RTLD_NEXT, "XML_ParserCreate_MM");
  }
  Parser p = real ? real(encoding, memsuite, separator) : NULL;
  disableReparseDeferral(p);
  return p;
}

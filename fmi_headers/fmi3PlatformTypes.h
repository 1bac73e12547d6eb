#ifndef fmi3PlatformTypes_h
#define fmi3PlatformTypes_h

/*
 * fmi3PlatformTypes.h -- the data types of the FMI 3.0 C API.
 *
 * Written for this project from the FMI 3.0 specification (Functional
 * Mock-up Interface 3.0.x, section 2.2.2 "Platform Dependent Definitions"),
 * like the FMI 2.0 headers beside it.  Used by the FMU and the importer.
 *
 * The declarations (names, types, enumerator order, macro values) are those of
 * the FMI 3.0.2 standard headers (https://github.com/modelica/fmi-standard,
 * tag v3.0.2, headers/), which carry this notice:
 *
 *   Copyright (C) 2008-2011 MODELISAR consortium,
 *                 2012-2024 Modelica Association Project "FMI"
 *                 All rights reserved.
 *
 *   This file is licensed by the copyright holders under the 2-Clause BSD
 *   License (https://opensource.org/licenses/BSD-2-Clause):
 *
 *   Redistribution and use in source and binary forms, with or without
 *   modification, are permitted provided that the following conditions are
 *   met:
 *
 *   - Redistributions of source code must retain the above copyright notice,
 *     this list of conditions and the following disclaimer.
 *
 *   - Redistributions in binary form must reproduce the above copyright
 *     notice, this list of conditions and the following disclaimer in the
 *     documentation and/or other materials provided with the distribution.
 *
 *   THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS
 *   "AS IS" AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT LIMITED
 *   TO, THE IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS FOR A
 *   PARTICULAR PURPOSE ARE DISCLAIMED. IN NO EVENT SHALL THE COPYRIGHT HOLDER
 *   OR CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT, INCIDENTAL, SPECIAL,
 *   EXEMPLARY, OR CONSEQUENTIAL DAMAGES (INCLUDING, BUT NOT LIMITED TO,
 *   PROCUREMENT OF SUBSTITUTE GOODS OR SERVICES; LOSS OF USE, DATA, OR
 *   PROFITS; OR BUSINESS INTERRUPTION) HOWEVER CAUSED AND ON ANY THEORY OF
 *   LIABILITY, WHETHER IN CONTRACT, STRICT LIABILITY, OR TORT (INCLUDING
 *   NEGLIGENCE OR OTHERWISE) ARISING IN ANY WAY OUT OF THE USE OF THIS
 *   SOFTWARE, EVEN IF ADVISED OF THE POSSIBILITY OF SUCH DAMAGE.
 */

#include <stdint.h>
#include <stdbool.h>

typedef void* fmi3Instance;             /* Pointer to an FMU instance */
typedef void* fmi3InstanceEnvironment;  /* Pointer to the importer's environment */
typedef void* fmi3FMUState;             /* Pointer to a saved FMU state */
typedef uint32_t fmi3ValueReference;    /* Handle of a variable's value */

typedef float    fmi3Float32;   /* Single precision floating point (32-bit) */
typedef double   fmi3Float64;   /* Double precision floating point (64-bit) */
typedef int8_t   fmi3Int8;      /* 8-bit signed integer */
typedef uint8_t  fmi3UInt8;     /* 8-bit unsigned integer */
typedef int16_t  fmi3Int16;     /* 16-bit signed integer */
typedef uint16_t fmi3UInt16;    /* 16-bit unsigned integer */
typedef int32_t  fmi3Int32;     /* 32-bit signed integer */
typedef uint32_t fmi3UInt32;    /* 32-bit unsigned integer */
typedef int64_t  fmi3Int64;     /* 64-bit signed integer */
typedef uint64_t fmi3UInt64;    /* 64-bit unsigned integer */
typedef bool     fmi3Boolean;   /* fmi3True or fmi3False */
typedef char     fmi3Char;      /* One character */
typedef const fmi3Char* fmi3String;  /* '\0'-terminated UTF-8 string */
typedef uint8_t  fmi3Byte;      /* Smallest addressable unit of the machine */
typedef const fmi3Byte* fmi3Binary;  /* Binary data (length passed separately) */
typedef bool     fmi3Clock;     /* fmi3ClockActive or fmi3ClockInactive */

/* Values of fmi3Boolean */
#define fmi3True  true
#define fmi3False false

/* Values of fmi3Clock */
#define fmi3ClockActive   true
#define fmi3ClockInactive false

#endif /* fmi3PlatformTypes_h */

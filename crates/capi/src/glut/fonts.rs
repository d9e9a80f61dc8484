//! The font data symbols behind `GLUT_STROKE_*` and `GLUT_BITMAP_*`. `freeglut_std.h`
//! declares them `extern void *glutStrokeRoman;` … and passes their addresses as font
//! handles, so each is one pointer-sized datum here; the text functions that take them
//! (`glutBitmapCharacter`, `glutStrokeCharacter`, …) are outside the modelled subset.
#![allow(non_upper_case_globals)]

/// A font handle's datum: the font's number in `freeglut_std.h`'s order.
#[repr(transparent)]
#[derive(Debug)]
pub struct Font(pub usize);

/// `GLUT_STROKE_ROMAN`.
#[no_mangle]
pub static glutStrokeRoman: Font = Font(0);
/// `GLUT_STROKE_MONO_ROMAN`.
#[no_mangle]
pub static glutStrokeMonoRoman: Font = Font(1);
/// `GLUT_BITMAP_9_BY_15`.
#[no_mangle]
pub static glutBitmap9By15: Font = Font(2);
/// `GLUT_BITMAP_8_BY_13`.
#[no_mangle]
pub static glutBitmap8By13: Font = Font(3);
/// `GLUT_BITMAP_TIMES_ROMAN_10`.
#[no_mangle]
pub static glutBitmapTimesRoman10: Font = Font(4);
/// `GLUT_BITMAP_TIMES_ROMAN_24`.
#[no_mangle]
pub static glutBitmapTimesRoman24: Font = Font(5);
/// `GLUT_BITMAP_HELVETICA_10`.
#[no_mangle]
pub static glutBitmapHelvetica10: Font = Font(6);
/// `GLUT_BITMAP_HELVETICA_12`.
#[no_mangle]
pub static glutBitmapHelvetica12: Font = Font(7);
/// `GLUT_BITMAP_HELVETICA_18`.
#[no_mangle]
pub static glutBitmapHelvetica18: Font = Font(8);

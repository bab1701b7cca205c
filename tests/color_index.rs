//! Colour-index state in an RGBA context (GL 1.5 §2.7, §2.8, §4.2.2,
//! §4.2.3): `glIndex`, `glIndexPointer`, `glIndexMask` and `glClearIndex`
//! set what the queries and attribute stacks report, and change no pixel.

mod common;
use common::*;
use softgl::*;

fn float(pname: GLenum) -> f32 {
    let mut v = -1.0;
    unsafe { glGetFloatv(pname, &mut v) };
    v
}

fn int(pname: GLenum) -> i32 {
    let mut v = -1;
    unsafe { glGetIntegerv(pname, &mut v) };
    v
}

#[test]
fn index_state_starts_as_table_6_5_says_and_is_set_by_every_form() {
    let _o = Offscreen::new(1, 1);
    assert_eq!(float(GL_CURRENT_INDEX), 1.0);
    assert_eq!(float(GL_INDEX_CLEAR_VALUE), 0.0);
    assert_eq!(int(GL_INDEX_WRITEMASK), -1, "all ones");
    let mut b = 1u8;
    unsafe { glGetBooleanv(GL_INDEX_MODE, &mut b) };
    assert_eq!(b, GL_FALSE);
    glIndexi(7);
    assert_eq!(float(GL_CURRENT_INDEX), 7.0);
    glIndexf(2.5);
    assert_eq!(float(GL_CURRENT_INDEX), 2.5);
    unsafe { glIndexubv([200u8].as_ptr()) };
    assert_eq!(float(GL_CURRENT_INDEX), 200.0);
    glIndexMask(0x0F);
    glClearIndex(3.0);
    assert_eq!((int(GL_INDEX_WRITEMASK), float(GL_INDEX_CLEAR_VALUE)), (0x0F, 3.0));
    glPushAttrib(GL_COLOR_BUFFER_BIT | GL_CURRENT_BIT);
    glIndexMask(0);
    glClearIndex(9.0);
    glIndexs(4);
    glPopAttrib();
    assert_eq!((int(GL_INDEX_WRITEMASK), float(GL_INDEX_CLEAR_VALUE), float(GL_CURRENT_INDEX)), (0x0F, 3.0, 200.0));
    // Allowed between glBegin and glEnd, and compiled into lists.
    glBegin(GL_POINTS);
    glIndexd(5.0);
    glEnd();
    glNewList(1, GL_COMPILE);
    glIndexi(11);
    glEndList();
    assert_eq!(float(GL_CURRENT_INDEX), 5.0);
    glCallList(1);
    assert_eq!(float(GL_CURRENT_INDEX), 11.0);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn the_index_array_is_client_state_that_feeds_the_current_index_only() {
    let o = Offscreen::new(2, 1);
    o.pixel_projection();
    let idx: [i16; 3] = [4, 5, 6];
    let pos: [f32; 6] = [0.5, 0.5, 1.5, 0.5, 0.5, 0.5];
    glIndexPointer(GL_SHORT, 0, idx.as_ptr().cast());
    glVertexPointer(2, GL_FLOAT, 0, pos.as_ptr().cast());
    glEnableClientState(GL_INDEX_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
    assert_eq!(glIsEnabled(GL_INDEX_ARRAY), GL_TRUE);
    assert_eq!((int(GL_INDEX_ARRAY_TYPE) as GLenum, int(GL_INDEX_ARRAY_STRIDE)), (GL_SHORT, 0));
    let mut p = std::ptr::null_mut();
    unsafe { glGetPointerv(GL_INDEX_ARRAY_POINTER, &mut p) };
    assert_eq!(p as usize, idx.as_ptr() as usize);
    glColor3f(1.0, 0.0, 0.0);
    glDrawArrays(GL_POINTS, 0, 2);
    assert_eq!(o.pixel(0, 0), [255, 0, 0, 255], "indices do not colour RGBA fragments");
    glArrayElement(2);
    assert_eq!(float(GL_CURRENT_INDEX), 6.0);
    glIndexPointer(GL_UNSIGNED_INT, 0, idx.as_ptr().cast());
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glIndexPointer(GL_INT, -4, idx.as_ptr().cast());
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(GL_INDEX_ARRAY);
    glPopClientAttrib();
    assert_eq!(glIsEnabled(GL_INDEX_ARRAY), GL_TRUE);
    glInterleavedArrays(GL_V2F, 0, pos.as_ptr().cast());
    assert_eq!(glIsEnabled(GL_INDEX_ARRAY), GL_FALSE, "glInterleavedArrays disables it");
}

//! The lecture's `.scn` and `.des` formats: the example files, and every kind of
//! malformed input reported at its exact file:line:col.

use minigl::lecture::{parse_des, parse_scene, Scene, SceneError};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

const PYRAMID_DES: &str = "5, 5
(0,0,0), (150,0,0), (150,150,0), (0,150,0), (75,75,150)
3,(0,1,4), 3,(1,2,4), 3,(2,3,4), 3,(0,4,3), 4,(0,3,2,1)
0.2, 0.5, 0.9
0.4
20
";

const PYRAMID_SCN: &str = "200, 1000, 45, 60     // scrn_dist, rho, theta, phi
1                     // number of objects in scene
pyramid.des
1.8, 1.0, 1.0         // sx, sy, sz
0, 0, 0               // rotation about x, y, z
200, 0, 0             // tx, ty, tz
1                     // number of light sources
500, 500, 500, 100    // x, y, z and intensity of the light
50                    // ambient light intensity
";

fn scenes_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenes")
}

/// Parses a `.des` text, expecting an error; returns (line, col, message).
fn des_err(text: &str) -> (usize, usize, String) {
    let e = parse_des(text, Path::new("t.des")).expect_err("the file should be rejected");
    assert_eq!(e.file, Path::new("t.des"));
    assert_eq!(
        e.to_string(),
        format!("t.des:{}:{}: {}", e.line, e.col, e.message)
    );
    (e.line, e.col, e.message)
}

/// Parses a scene with in-memory object files.
fn scene_with(scn: &str, files: &[(&str, &str)]) -> Result<Scene, SceneError> {
    let files: HashMap<PathBuf, Vec<u8>> = files
        .iter()
        .map(|(n, t)| (Path::new("dir").join(n), t.as_bytes().to_vec()))
        .collect();
    parse_scene(scn, Path::new("dir/s.scn"), |p| {
        files
            .get(p)
            .cloned()
            .ok_or_else(|| std::io::Error::new(std::io::ErrorKind::NotFound, "no such file"))
    })
}

fn scn_err(scn: &str, files: &[(&str, &str)]) -> SceneError {
    scene_with(scn, files).expect_err("the scene should be rejected")
}

fn pos(e: &SceneError) -> (String, usize, usize) {
    (e.file.display().to_string(), e.line, e.col)
}

#[test]
fn lecture_pyramid_des_parses() {
    let o = parse_des(PYRAMID_DES, Path::new("pyramid.des")).unwrap();
    assert_eq!(o.des_points.len(), 5);
    assert_eq!(o.des_points[4].to_array(), [75.0, 75.0, 150.0]);
    let indices: Vec<Vec<usize>> = o.polygons.iter().map(|p| p.indices.clone()).collect();
    assert_eq!(
        indices,
        vec![
            vec![0, 1, 4],
            vec![1, 2, 4],
            vec![2, 3, 4],
            vec![0, 4, 3],
            vec![0, 3, 2, 1]
        ]
    );
    let m = o.material;
    assert_eq!([m.kr, m.kg, m.kb, m.ks, m.n], [0.2, 0.5, 0.9, 0.4, 20.0]);
    // Identity transform: world = file points.
    assert_eq!(o.world, o.des_points);
}

#[test]
fn shipped_pyramid_files_are_the_lecture_text() {
    let des = std::fs::read_to_string(scenes_dir().join("pyramid.des")).unwrap();
    let scn = std::fs::read_to_string(scenes_dir().join("pyramid.scn")).unwrap();
    assert_eq!(des, PYRAMID_DES);
    assert_eq!(scn, PYRAMID_SCN);
}

#[test]
fn lecture_pyramid_scene_loads_from_disk() {
    let s = Scene::load(scenes_dir().join("pyramid.scn")).unwrap();
    assert_eq!(
        [s.view.scrn_dist, s.view.rho, s.view.theta, s.view.phi],
        [200.0, 1000.0, 45.0, 60.0]
    );
    assert_eq!(s.objects.len(), 1);
    let o = &s.objects[0];
    assert_eq!(o.name, "pyramid.des");
    assert_eq!(o.transform.scale, [1.8, 1.0, 1.0]);
    assert_eq!(o.transform.rotate, [0.0, 0.0, 0.0]);
    assert_eq!(o.transform.translate, [200.0, 0.0, 0.0]);
    assert_eq!(s.lights.len(), 1);
    let l = s.lights[0];
    assert_eq!([l.x, l.y, l.z, l.ip], [500.0, 500.0, 500.0, 100.0]);
    assert_eq!(s.ia, 50.0);
    // Scale then translate.
    assert_eq!(o.world[1].to_array(), [1.8 * 150.0 + 200.0, 0.0, 0.0]);
    assert_eq!(o.world[4].to_array(), [1.8 * 75.0 + 200.0, 75.0, 150.0]);
}

#[test]
fn separators_comments_and_layout_are_free() {
    let text = "// a triangle\n3 1 (0 0 0) (1 0 0)(0 1 0)   3 (0 1 2)\n\
                0.1 0.2 0.3 // rgb\n0.0\n0 // exponent\n";
    let o = parse_des(text, Path::new("t.des")).unwrap();
    assert_eq!(o.des_points[1].to_array(), [1.0, 0.0, 0.0]);
    assert_eq!(o.polygons[0].indices, vec![0, 1, 2]);
    assert_eq!(o.material.kb, 0.3);
    // Numbers: signs, exponents, no digits before the point, comment glued on.
    let text = "3,1\n(-1.5e1, +2., .5),(1,0,0),(0,1,0)\n3,(0,1,2)\n1,1,1,1,2//x";
    let o = parse_des(text, Path::new("t.des")).unwrap();
    assert_eq!(o.des_points[0].to_array(), [-15.0, 2.0, 0.5]);
    assert_eq!(o.material.n, 2.0);
}

#[test]
fn des_fewer_points_than_declared() {
    let (l, c, m) = des_err("4, 1\n(0,0,0), (1,0,0), (0,1,0)\n3,(0,1,2)\n1,1,1\n1\n1\n");
    assert_eq!((l, c), (3, 1));
    assert_eq!(m, "expected '(' starting point 4 of 4, found '3'");
}

#[test]
fn des_more_points_than_declared() {
    let (l, c, m) = des_err("2, 1\n(0,0,0), (1,0,0), (0,1,0)\n3,(0,1,2)\n1,1,1\n1\n1\n");
    assert_eq!((l, c), (2, 19));
    assert!(m.contains("more than the 2 points declared"), "{m}");
}

#[test]
fn des_more_polygons_than_declared() {
    let (l, c, m) =
        des_err("3, 1\n(0,0,0),(1,0,0),(0,1,0)\n3,(0,1,2), 3,(2,1,0)\n0.5,0.5,0.5\n0.5\n10\n");
    assert_eq!((l, c), (3, 12));
    assert!(m.contains("more than the 1 polygons declared"), "{m}");
}

#[test]
fn des_fewer_polygons_than_declared() {
    let (l, c, m) = des_err("3, 2\n(0,0,0),(1,0,0),(0,1,0)\n3,(0,1,2)\n0.5,0.5,0.5\n0.5\n10\n");
    assert_eq!((l, c), (4, 1));
    assert_eq!(
        m,
        "expected the vertex count of polygon 2 of 2 (a non-negative integer), found '0.5'"
    );
}

#[test]
fn des_polygon_with_more_indices_than_its_count() {
    let (l, c, m) = des_err("3, 1\n(0,0,0),(1,0,0),(0,1,0)\n3,(0,1,2,0)\n1,1,1\n1\n1\n");
    assert_eq!((l, c), (3, 10));
    assert_eq!(
        m,
        "expected ')' closing the 3 vertex indices of polygon 1 of 1, found '0'"
    );
}

#[test]
fn des_polygon_with_fewer_indices_than_its_count() {
    let (l, c, m) = des_err("3, 1\n(0,0,0),(1,0,0),(0,1,0)\n4,(0,1,2)\n1,1,1\n1\n1\n");
    assert_eq!((l, c), (3, 9));
    assert_eq!(
        m,
        "expected vertex index 4 of 4 of polygon 1 of 1 (a non-negative integer), found ')'"
    );
}

#[test]
fn des_index_out_of_range() {
    let (l, c, m) = des_err("3, 1\n(0,0,0),(1,0,0),(0,1,0)\n3,(0, 1, 3)\n1,1,1\n1\n1\n");
    assert_eq!((l, c), (3, 10));
    assert_eq!(
        m,
        "vertex index 3 of polygon 1 of 1 is out of range: the object has 3 points, indices 0 to 2"
    );
}

#[test]
fn des_polygon_of_fewer_than_three_vertices() {
    let (l, c, m) = des_err("3, 2\n(0,0,0),(1,0,0),(0,1,0)\n3,(0,1,2)  2,(0,1)\n1,1,1\n1\n1\n");
    assert_eq!((l, c), (3, 12));
    assert_eq!(
        m,
        "polygon 2 of 2 has 2 vertices; a polygon needs at least 3"
    );
}

#[test]
fn des_coefficients_outside_unit_interval() {
    let base = "3, 1\n(0,0,0),(1,0,0),(0,1,0)\n3,(0,1,2)\n";
    let (l, c, m) = des_err(&format!("{base}0.2, 0.5, 1.5\n0.4\n20\n"));
    assert_eq!((l, c), (4, 11));
    assert_eq!(m, "the diffuse coefficient kb must be in [0, 1], found 1.5");
    let (l, c, m) = des_err(&format!("{base}-0.2, 0.5, 0.5\n0.4\n20\n"));
    assert_eq!((l, c), (4, 1));
    assert_eq!(
        m,
        "the diffuse coefficient kr must be in [0, 1], found -0.2"
    );
    let (l, c, m) = des_err(&format!("{base}0.2, 0.5, 0.5\n  1.01\n20\n"));
    assert_eq!((l, c), (5, 3));
    assert_eq!(
        m,
        "the specular coefficient ks must be in [0, 1], found 1.01"
    );
    let (l, c, m) = des_err(&format!("{base}0.2, 0.5, 0.5\n1\n-3\n"));
    assert_eq!((l, c), (6, 1));
    assert_eq!(m, "the specular exponent n must be >= 0, found -3");
}

#[test]
fn des_bad_numbers() {
    let base = "3, 1\n(0,0,0),(1,0,0),(0,1,0)\n3,(0,1,2)\n";
    let (l, c, m) = des_err(&format!("{base}0.2, 0.5x, 0.9\n0.4\n20\n"));
    assert_eq!((l, c), (4, 6));
    assert_eq!(
        m,
        "expected the diffuse coefficient kg (a number), found '0.5x'"
    );
    let (l, c, m) = des_err("3, 1\n(0,0,nan),(1,0,0),(0,1,0)\n");
    assert_eq!((l, c), (2, 6));
    assert_eq!(m, "expected z of point 1 of 3 (a number), found 'nan'");
    let (l, c, m) = des_err("3, 1\n(0,1e999,0),(1,0,0),(0,1,0)\n");
    assert_eq!((l, c), (2, 4));
    assert_eq!(m, "y of point 1 of 3: '1e999' is out of range for a number");
    // Counts are non-negative integers.
    let (l, c, m) = des_err("5.0, 1\n");
    assert_eq!((l, c), (1, 1));
    assert_eq!(
        m,
        "expected the number of points (a non-negative integer), found '5.0'"
    );
    let (l, c, m) = des_err("3 -1\n");
    assert_eq!((l, c), (1, 3));
    assert_eq!(
        m,
        "expected the number of polygons (a non-negative integer), found '-1'"
    );
    // An empty value between two commas.
    let (l, c, m) = des_err("3,,1\n");
    assert_eq!((l, c), (1, 3));
    assert_eq!(
        m,
        "expected the number of polygons (a non-negative integer), found ','"
    );
}

#[test]
fn des_missing_parenthesis() {
    let (l, c, m) = des_err("3, 1\n(0,0,0, (1,0,0),(0,1,0)\n");
    assert_eq!((l, c), (2, 9));
    assert_eq!(m, "expected ')' closing point 1 of 3, found '('");
    let (l, c, m) = des_err("3, 1\n0,0,0\n");
    assert_eq!((l, c), (2, 1));
    assert_eq!(m, "expected '(' starting point 1 of 3, found '0'");
}

#[test]
fn des_trailing_garbage() {
    let (l, c, m) = des_err(&format!("{PYRAMID_DES}   extra // comment\n"));
    assert_eq!((l, c), (7, 4));
    assert_eq!(
        m,
        "expected end of file after the specular exponent, found 'extra'"
    );
    let (l, c, m) = des_err(&format!("{}, 1", PYRAMID_DES.trim_end()));
    assert_eq!((l, c), (6, 5));
    assert_eq!(
        m,
        "expected end of file after the specular exponent, found '1'"
    );
}

#[test]
fn des_ends_early() {
    let (l, c, m) = des_err("3, 1\n(0,0,0),(1,0,0),(0,1,0)\n3,(0,1,2)\n0.2, 0.5, 0.9\n0.4 // ks\n");
    // Reported just after the last item.
    assert_eq!((l, c), (5, 4));
    assert_eq!(
        m,
        "expected the specular exponent n (a number), found end of file"
    );
    let (l, c, m) = des_err("");
    assert_eq!((l, c), (1, 1));
    assert_eq!(
        m,
        "expected the number of points (a non-negative integer), found end of file"
    );
}

#[test]
fn des_columns_count_characters() {
    // Two-byte characters in a comment before the error do not shift columns.
    let (l, c, _) = des_err("// ρθφ\n3, 1 // ééé\n(0,0,0),(1,0,0),(0,1,0)\n3,(0,1,x)\n");
    assert_eq!((l, c), (4, 8));
    let (l, c, _) = des_err("3, 1 (0,0,0),(1,0,0),(0,1,0) 3,(0,1,2) 0.1 0.2 é");
    assert_eq!((l, c), (1, 48));
}

#[test]
fn scene_example_errors_name_the_scene_file() {
    let ok = [("pyramid.des", PYRAMID_DES)];
    // scrn_dist must be positive.
    let e = scn_err(&PYRAMID_SCN.replacen("200", "0", 1), &ok);
    assert_eq!(pos(&e), ("dir/s.scn".into(), 1, 1));
    assert_eq!(
        e.message,
        "the screen distance scrn_dist must be > 0, found 0"
    );
    // Negative light intensity.
    let e = scn_err(
        &PYRAMID_SCN.replace("500, 500, 500, 100", "500, 500, 500, -1"),
        &ok,
    );
    assert_eq!(pos(&e), ("dir/s.scn".into(), 8, 16));
    assert_eq!(
        e.message,
        "the intensity of light 1 of 1 must be >= 0, found -1"
    );
    // Trailing garbage after the ambient intensity.
    let e = scn_err(&format!("{PYRAMID_SCN}7\n"), &ok);
    assert_eq!(pos(&e), ("dir/s.scn".into(), 10, 1));
    assert_eq!(
        e.message,
        "expected end of file after the ambient intensity, found '7'"
    );
    // Two lights declared, one given: the ambient value is read as the second
    // light's x and the file ends.
    let e = scn_err(
        &PYRAMID_SCN.replace(
            "1                     // number of light",
            "2 // number of light",
        ),
        &ok,
    );
    assert_eq!(pos(&e), ("dir/s.scn".into(), 9, 3));
    assert_eq!(
        e.message,
        "expected y of light 2 of 2 (a number), found end of file"
    );
    // More objects declared than given: the number of lights is read as a name.
    let e = scn_err(&PYRAMID_SCN.replacen("1 ", "2 ", 1), &ok);
    assert_eq!(pos(&e), ("dir/s.scn".into(), 7, 1));
    assert_eq!(
        e.message,
        "cannot read object file '1' (dir/1): no such file"
    );
}

#[test]
fn scene_missing_object_file_is_reported_at_its_name() {
    let e = scn_err(&PYRAMID_SCN.replace("pyramid.des", "  cube.des"), &[]);
    assert_eq!(pos(&e), ("dir/s.scn".into(), 3, 3));
    assert_eq!(
        e.message,
        "cannot read object file 'cube.des' (dir/cube.des): no such file"
    );
    assert!(e
        .to_string()
        .starts_with("dir/s.scn:3:3: cannot read object file"));
}

#[test]
fn scene_error_inside_object_file_names_the_object_file() {
    let bad = PYRAMID_DES.replace("3,(2,3,4)", "3,(2,3,9)");
    let e = scn_err(PYRAMID_SCN, &[("pyramid.des", &bad)]);
    assert_eq!(pos(&e), ("dir/pyramid.des".into(), 3, 30));
    assert!(e
        .message
        .starts_with("vertex index 9 of polygon 3 of 5 is out of range"));
}

#[test]
fn scene_file_that_cannot_be_read() {
    let e = Scene::load("/nonexistent/x.scn").unwrap_err();
    assert_eq!((e.line, e.col), (0, 0));
    assert_eq!(e.file, Path::new("/nonexistent/x.scn"));
    assert!(e
        .to_string()
        .starts_with("/nonexistent/x.scn: cannot read scene file:"));
    assert!(
        e.message.starts_with("cannot read scene file:"),
        "{}",
        e.message
    );
}

#[test]
fn missing_object_file_on_disk() {
    let dir = std::env::temp_dir().join(format!("minigl-lecture-parse-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scn = dir.join("s.scn");
    std::fs::write(&scn, PYRAMID_SCN.replace("pyramid.des", "absent.des")).unwrap();
    let e = Scene::load(&scn).unwrap_err();
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!((e.file.clone(), e.line, e.col), (scn.clone(), 3, 1));
    assert!(
        e.message
            .starts_with("cannot read object file 'absent.des' ("),
        "{}",
        e.message
    );
}

#[test]
fn invalid_utf8_is_an_error_at_its_position() {
    let dir = std::env::temp_dir().join(format!("minigl-lecture-utf8-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scn = dir.join("s.scn");
    std::fs::write(&scn, PYRAMID_SCN).unwrap();
    let mut des = PYRAMID_DES.as_bytes().to_vec();
    des.splice(8..8, [0xffu8]);
    std::fs::write(dir.join("pyramid.des"), des).unwrap();
    let e = Scene::load(&scn).unwrap_err();
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(
        (e.file.clone(), e.line, e.col),
        (dir.join("pyramid.des"), 2, 4)
    );
    assert_eq!(e.message, "the file is not valid UTF-8 text");
}

#[test]
fn no_prefix_panics_or_is_accepted() {
    // Every prefix of the example files up to their last value is an error.
    let last = PYRAMID_DES.rfind("20").unwrap();
    for cut in 0..=last {
        assert!(parse_des(&PYRAMID_DES[..cut], Path::new("t.des")).is_err());
    }
    let last = PYRAMID_SCN.rfind("50").unwrap();
    for cut in 0..=last {
        let r = scene_with(&PYRAMID_SCN[..cut], &[("pyramid.des", PYRAMID_DES)]);
        assert!(r.is_err(), "prefix of {cut} bytes accepted");
    }
}

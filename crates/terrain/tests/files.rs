//! PNG + sidecar + preview files: round trips, the paper's 8-bit convention, and bad input.

use std::path::{Path, PathBuf};

use hexapod_terrain::{
    decode_grey_png, read_grey_png, read_heightmap, read_heightmap_with, write_heightmap_files,
    write_terrain_files, Heightmap, Sidecar, TerrainError, TerrainKind, TerrainSpec,
};

/// A fresh empty directory under the system temp dir.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hexapod-terrain-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create scratch dir");
    dir
}

fn encode(width: u32, height: u32, color: png::ColorType, depth: png::BitDepth, data: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    let mut e = png::Encoder::new(&mut out, width, height);
    e.set_color(color);
    e.set_depth(depth);
    let mut w = e.write_header().expect("header");
    w.write_image_data(data).expect("data");
    w.finish().expect("finish");
    out
}

#[test]
fn sixteen_bit_round_trip_is_within_one_grey_level() {
    let dir = scratch("roundtrip");
    for kind in TerrainKind::ALL {
        let terrain = TerrainSpec::default_for(kind).generate(3).expect("generates");
        let out = dir.join(format!("{kind}.png"));
        let stats = write_terrain_files(&terrain, &out).expect("writes");
        assert_eq!(stats.kind, kind);
        let back = read_heightmap(&out).expect("reads back");
        let m = &terrain.heightmap;
        assert_eq!(
            (back.rows(), back.cols(), back.centre(), back.half_size()),
            (m.rows(), m.cols(), m.centre(), m.half_size())
        );
        let sidecar = Sidecar::read(&dir.join(format!("{kind}.json"))).expect("sidecar");
        let level = sidecar.size[2] / 65535.0;
        let worst = m.heights().iter().zip(back.heights()).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(worst <= level, "{kind}: error {worst} > one level {level}");
        // serde_json reads a float back to within an ulp, not always bit for bit.
        assert_eq!(
            sidecar.obstacles.len(),
            terrain.obstacles.len(),
            "{kind}: the sidecar carries the obstacles"
        );
        for (a, b) in sidecar.obstacles.iter().zip(&terrain.obstacles) {
            let close = |u: f64, v: f64| (u - v).abs() <= 1e-12 * u.abs().max(1.0);
            let same_kind = std::mem::discriminant(a) == std::mem::discriminant(b);
            let (ca, cb) = (a.centre_m(), b.centre_m());
            assert!(same_kind && close(ca[0], cb[0]) && close(ca[1], cb[1]), "{kind}: {a:?} vs {b:?}");
            assert!(close(a.footprint_radius_m(), b.footprint_radius_m()), "{kind}: {a:?} vs {b:?}");
        }
        let preview = read_png_info(&dir.join(format!("{kind}.preview.png")));
        let step = m.rows().max(m.cols()).div_ceil(hexapod_terrain::PREVIEW_MAX_SIDE);
        let side = |n: usize| n.div_ceil(step) as u32;
        assert_eq!(preview, (png::ColorType::Rgb, side(m.cols()), side(m.rows())));
        let json = serde_json::to_value(&stats).expect("stats serialise");
        assert!(json["max_slope_deg"].is_number() && json["min_height_m"].is_number());
    }
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .expect("dir")
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().starts_with('.'))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
}

fn read_png_info(path: &Path) -> (png::ColorType, u32, u32) {
    let bytes = std::fs::read(path).expect("preview exists");
    let reader = png::Decoder::new(std::io::Cursor::new(bytes)).read_info().expect("valid png");
    let info = reader.info();
    (info.color_type, info.width, info.height)
}

#[test]
fn image_top_row_is_plus_y_and_grey_rises_with_height() {
    let dir = scratch("orientation");
    // h = 0.1·y + 0.01·x: highest at +y (top of the image) and at +x (right).
    let map = Heightmap::from_fn(3, 4, [0.0, 0.0], [1.5, 1.0], |x, y| 0.1 * y + 0.01 * x).expect("valid");
    let out = dir.join("ramp.png");
    write_heightmap_files(&map, &out).expect("writes");
    let img = read_grey_png(&out).expect("reads");
    assert_eq!((img.width, img.height, img.bit_depth), (4, 3, 16));
    assert_eq!(img.samples[3], 65535, "top-right pixel is the highest vertex (+x, +y)");
    assert_eq!(img.samples[8], 0, "bottom-left pixel is the lowest vertex (-x, -y)");
    assert!(img.samples[0] > img.samples[4] && img.samples[4] > img.samples[8], "rows must descend in y");
}

#[test]
fn eight_bit_follows_the_paper_convention() {
    let dir = scratch("eightbit");
    // 3 wide × 2 high; top row 0, 128, 255; bottom row 255, 255, 0.
    let bytes = encode(3, 2, png::ColorType::Grayscale, png::BitDepth::Eight, &[0, 128, 255, 255, 255, 0]);
    let path = dir.join("paper.png");
    std::fs::write(&path, bytes).expect("write");
    let sidecar =
        Sidecar::from_json(r#"{"size": [1.84, 1.2, 0.6, 0.1], "pos": [0, 0, -0.3]}"#, Path::new("x.json"))
            .expect("valid sidecar");
    let m = read_heightmap_with(&path, &sidecar).expect("reads");
    // Image top row is the +y edge (row 1), left column the -x edge.
    assert!((m.get(1, 0) + 0.3).abs() < 1e-12, "0 is the lowest");
    assert!((m.get(1, 2) - 0.3).abs() < 1e-12, "255 is the highest");
    assert!((m.get(1, 1) - (-0.3 + 0.6 * 128.0 / 255.0)).abs() < 1e-12);
    assert!((m.get(0, 2) + 0.3).abs() < 1e-12);
    assert_eq!(m.x_range(), [-1.84, 1.84]);
}

fn png_reason(result: Result<impl std::fmt::Debug, TerrainError>, file: &Path) -> String {
    match result {
        Err(TerrainError::Png { path, reason }) => {
            assert_eq!(path, file, "error must name the file");
            reason
        }
        other => panic!("expected a PNG error, got {other:?}"),
    }
}

/// A PNG with only a signature, an IHDR for `w × h` 16-bit grey, and IEND.
fn header_only_png(w: u32, h: u32) -> Vec<u8> {
    let mut out = vec![137, 80, 78, 71, 13, 10, 26, 10];
    let mut ihdr = Vec::new();
    ihdr.extend_from_slice(&w.to_be_bytes());
    ihdr.extend_from_slice(&h.to_be_bytes());
    ihdr.extend_from_slice(&[16, 0, 0, 0, 0]);
    for (kind, data) in [(*b"IHDR", ihdr.as_slice()), (*b"IEND", &[][..])] {
        out.extend_from_slice(&(data.len() as u32).to_be_bytes());
        let mut chunk = kind.to_vec();
        chunk.extend_from_slice(data);
        out.extend_from_slice(&chunk);
        out.extend_from_slice(&crc32(&chunk).to_be_bytes());
    }
    out
}

fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 == 1 { (crc >> 1) ^ 0xEDB8_8320 } else { crc >> 1 };
        }
    }
    !crc
}

#[test]
fn bad_pngs_give_errors_naming_the_file() {
    let f = Path::new("maps/bad.png");
    let rgb = encode(2, 2, png::ColorType::Rgb, png::BitDepth::Eight, &[0; 12]);
    assert!(png_reason(decode_grey_png(&rgb, f), f).contains("grayscale"));
    let ga = encode(2, 2, png::ColorType::GrayscaleAlpha, png::BitDepth::Eight, &[0; 8]);
    assert!(png_reason(decode_grey_png(&ga, f), f).contains("grayscale"));
    let good = encode(40, 40, png::ColorType::Grayscale, png::BitDepth::Sixteen, &[7; 3200]);
    assert!(decode_grey_png(&good, f).is_ok());
    for cut in [good.len() / 2, 30, 10] {
        png_reason(decode_grey_png(&good[..cut], f), f);
    }
    assert!(png_reason(decode_grey_png(&header_only_png(0, 0), f), f).contains("0×0"));
    assert!(png_reason(decode_grey_png(&header_only_png(100_000, 100_000), f), f).contains("larger than"));
    assert!(png_reason(decode_grey_png(b"GIF89a not a png at all", f), f).contains("not a PNG"));
    let one_px = encode(1, 1, png::ColorType::Grayscale, png::BitDepth::Eight, &[0]);
    let sidecar = Sidecar::from_json(r#"{"size": [1, 1, 1, 1], "pos": [0, 0, 0]}"#, f).expect("valid");
    let img = decode_grey_png(&one_px, f).expect("decodes");
    assert!(png_reason(hexapod_terrain::heightmap_from_grey(&img, &sidecar, f), f).contains("2×2"));
}

#[test]
fn bad_sidecars_and_missing_files_name_the_file_and_field() {
    let dir = scratch("badsidecar");
    let terrain = TerrainSpec::default_for(TerrainKind::Flat).generate(0).expect("generates");
    let out = dir.join("map.png");
    write_terrain_files(&terrain, &out).expect("writes");
    let json = dir.join("map.json");
    std::fs::write(&json, r#"{"size": [3, -2, 0.001, 0.1], "pos": [2, 0, 0], "rows": 201, "cols": 301}"#)
        .expect("w");
    match read_heightmap(&out) {
        Err(TerrainError::Sidecar { path, field, .. }) => {
            assert_eq!((path, field.as_str()), (json.clone(), "size[1] (radius_y)"))
        }
        other => panic!("expected a sidecar error, got {other:?}"),
    }
    std::fs::write(&json, r#"{"size": [3, 2, 0.001, 0.1], "pos": [2, 0, 0], "rows": 200, "cols": 301}"#)
        .expect("w");
    assert!(png_reason(read_heightmap(&out), &out).contains("rows"));
    std::fs::write(&json, r#"{"size": [3, 2, 0.001, 0.1], "pos": [2, 0"#).expect("w");
    assert!(matches!(read_heightmap(&out), Err(TerrainError::Sidecar { path, .. }) if path == json));
    std::fs::remove_file(&json).expect("rm");
    let e = read_heightmap(&out).expect_err("no sidecar");
    assert!(matches!(&e, TerrainError::Io { path, .. } if *path == json), "{e}");
    let e = read_heightmap(&dir.join("absent.png")).expect_err("no files");
    assert!(e.to_string().contains("absent.json"), "{e}");
}

#[test]
fn failed_writes_leave_no_files() {
    let dir = scratch("atomic");
    let terrain = TerrainSpec::default_for(TerrainKind::Perlin).generate(1).expect("generates");
    let e = write_terrain_files(&terrain, &dir.join("missing-dir/map.png")).expect_err("no dir");
    assert!(e.to_string().contains("missing-dir"), "{e}");
    assert!(write_terrain_files(&terrain, &dir.join("map.txt")).is_err());
    // The sidecar's target is a directory: its rename fails after the PNG and preview were moved into place.
    std::fs::create_dir(dir.join("map.json")).expect("mkdir");
    std::fs::write(dir.join("map.json/keep"), b"x").expect("block the rename");
    assert!(write_terrain_files(&terrain, &dir.join("map.png")).is_err());
    let names: Vec<String> = std::fs::read_dir(&dir)
        .expect("dir")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, vec!["map.json".to_string()], "partial files left");
}

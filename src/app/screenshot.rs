//! Saving a screenshot of the window as a PNG, atomically.

/// Writes `image` to `path` (or `acmlab-screenshot-<time>.png`); the name written.
pub fn save_screenshot(
    image: &egui::ColorImage,
    path: Option<&std::path::Path>,
) -> Result<String, String> {
    let name = match path {
        Some(p) => p.display().to_string(),
        None => format!(
            "acmlab-screenshot-{}.png",
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_secs())
        ),
    };
    let rgba: Vec<u8> = image.pixels.iter().flat_map(|c| c.to_array()).collect();
    let img = image::RgbaImage::from_raw(image.size[0] as u32, image.size[1] as u32, rgba)
        .ok_or("bad screenshot size")?;
    let mut bytes = Vec::new();
    img.write_to(
        &mut std::io::Cursor::new(&mut bytes),
        image::ImageFormat::Png,
    )
    .map_err(|e| e.to_string())?;
    crate::io::AtomicFile::create(std::path::Path::new(&name))
        .and_then(|f| f.write_all_and_commit(&bytes))
        .map_err(|e| e.to_string())?;
    Ok(name)
}

//! Adapter and device creation. Headless (no surface) works on machines without a GPU
//! through Mesa's lavapipe (Vulkan) or llvmpipe (GL); the adapter used is reported.

/// Rendering could not start or failed.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No adapter at all.
    #[error(
        "no graphics adapter found (on a machine without a GPU install Mesa's software Vulkan: apt-get install mesa-vulkan-drivers libvulkan1)"
    )]
    NoAdapter,
    /// The device could not be created.
    #[error("cannot create a graphics device on {adapter}: {message}")]
    Device {
        /// Adapter description.
        adapter: String,
        /// wgpu's message.
        message: String,
    },
    /// Reading a frame back failed.
    #[error("cannot read the rendered frame back: {0}")]
    Readback(String),
}

/// A device with its queue and the adapter it runs on.
pub struct Gpu {
    /// The adapter.
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
}

/// One line describing an adapter: name, backend, type, driver.
pub fn describe(info: &wgpu::AdapterInfo) -> String {
    format!(
        "{} ({:?}, {:?}, {} {})",
        info.name, info.backend, info.device_type, info.driver, info.driver_info
    )
}

impl Gpu {
    /// A device without any window: the software adapter if there is one, else any adapter.
    pub fn headless() -> Result<Self, RenderError> {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = wgpu::Backends::from_env().unwrap_or(wgpu::Backends::all());
        // Validation layers only when asked for (Debian's reject naga's SPIR-V spuriously).
        desc.flags = wgpu::InstanceFlags::empty().with_env();
        let instance = wgpu::Instance::new(desc);
        let request = |fallback: bool| {
            pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::None,
                force_fallback_adapter: fallback,
                compatible_surface: None,
                apply_limit_buckets: false,
            }))
        };
        let adapter = request(true)
            .or_else(|_| request(false))
            .map_err(|_| RenderError::NoAdapter)?;
        let limits = wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits());
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("acmlab headless"),
            required_features: wgpu::Features::empty(),
            required_limits: limits,
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
            memory_hints: wgpu::MemoryHints::Performance,
            trace: wgpu::Trace::Off,
        }))
        .map_err(|e| RenderError::Device {
            adapter: describe(&adapter.get_info()),
            message: e.to_string(),
        })?;
        log::info!("rendering on {}", describe(&adapter.get_info()));
        Ok(Self {
            adapter,
            device,
            queue,
        })
    }

    /// Description of the adapter.
    pub fn adapter_name(&self) -> String {
        describe(&self.adapter.get_info())
    }
}

/// The highest sample count ≤ `wanted` that `format` supports on `adapter` (1 if none).
pub fn supported_samples(adapter: &wgpu::Adapter, format: wgpu::TextureFormat, wanted: u32) -> u32 {
    let flags = adapter.get_texture_format_features(format).flags;
    let mut s = wanted.max(1);
    while s > 1 && !flags.sample_count_supported(s) {
        s /= 2;
    }
    s
}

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
    /// The device reported an error (e.g. out of memory for a large frame with many samples).
    #[error("the graphics device failed: {0} (try a smaller --width/--height or --msaa 1)")]
    Gpu(String),
}

/// A device with its queue and the adapter it runs on.
pub struct Gpu {
    /// The adapter.
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// The first error the device reported outside any error scope, kept until taken.
    errors: std::sync::Arc<std::sync::Mutex<Option<String>>>,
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
        Ok(Self::with_error_handler(adapter, device, queue))
    }

    /// Wraps a device, catching its uncaptured errors (which would otherwise panic).
    pub fn with_error_handler(
        adapter: wgpu::Adapter,
        device: wgpu::Device,
        queue: wgpu::Queue,
    ) -> Self {
        let errors: std::sync::Arc<std::sync::Mutex<Option<String>>> = Default::default();
        let sink = errors.clone();
        device.on_uncaptured_error(std::sync::Arc::new(move |e: wgpu::Error| {
            if let Ok(mut slot) = sink.lock()
                && slot.is_none()
            {
                *slot = Some(
                    e.to_string()
                        .lines()
                        .next()
                        .unwrap_or("unknown error")
                        .to_string(),
                );
            }
        }));
        Self {
            adapter,
            device,
            queue,
            errors,
        }
    }

    /// Wraps a device someone else owns (eframe's), leaving its error handling as it is.
    pub fn shared(adapter: wgpu::Adapter, device: wgpu::Device, queue: wgpu::Queue) -> Self {
        Self {
            adapter,
            device,
            queue,
            errors: Default::default(),
        }
    }

    /// The device's first uncaptured error since the last call, as an error.
    pub fn check(&self) -> Result<(), RenderError> {
        match self.errors.lock().ok().and_then(|mut e| e.take()) {
            Some(message) => Err(RenderError::Gpu(message)),
            None => Ok(()),
        }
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

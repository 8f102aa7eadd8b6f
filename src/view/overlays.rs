//! What the user can switch on in a view of the mechanism.

/// How the MFC layers are coloured.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum LayerColoring {
    /// The MFC's copper/amber look.
    #[default]
    Material,
    /// By the applied voltage (dark → bright amber).
    Voltage,
    /// By the layer strain x4/L (blue = compressed, red = stretched).
    Strain,
}

/// Switchable overlays and display settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Overlays {
    /// Torsion springs as discs and traction springs as bars, coloured by their load.
    pub springs: bool,
    /// Colouring of the active layers.
    pub layer_coloring: LayerColoring,
    /// The path of the flap tip.
    pub trace: bool,
    /// Display exaggeration of the active layers' extension x4 (1 = true scale).
    pub exaggeration: f32,
}

impl Default for Overlays {
    fn default() -> Self {
        Self {
            springs: false,
            layer_coloring: LayerColoring::Material,
            trace: false,
            exaggeration: 1.0,
        }
    }
}

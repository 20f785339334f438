/*!
\ingroup PkgDataDependentTriangulationConcepts
\cgalConcept

The requirements on a traits class that provides the reduced C<sup>1</sup> Clough-Tocher
macro-element on a triangle `(p0, p1, p2)`: its 19 Bernstein-Bezier coefficients from values and
gradients at the vertices, the location of a point in the split, the value, gradient and Hessian
of the spline, and its thin-plate energy. The construction is described in
\ref Section_DDT_planar_element; the spatial variant in \ref Section_DDT_spatial_element.

The triangle is split at its centroid `C` into the three micro-triangles
`T_k = (p_{k+1}, p_{k+2}, C)` (indices modulo 3); the spline is a cubic on each of them.
All functors take the three vertices of the macro-triangle explicitly; the traits store nothing.

<b>Degenerate input.</b> Every functor that takes the vertices (and not a precomputed `Location`)
has the precondition that `p0`, `p1`, `p2` are not collinear, checked with the kernel's exact
collinearity predicate (`CGAL_precondition`; with preconditions disabled the result is
undefined: divisions by zero). Near-degenerate triangles are valid input, but the spline may have
very large second derivatives on them (its energy typically blows up as the area tends to zero),
and with a floating-point kernel the barycentric coordinates lose accuracy.

<b>Outside the triangle.</b> A query point may lie anywhere. It is evaluated on the cubic of the
micro-triangle opposite the smallest barycentric coordinate, i.e. each cubic piece is continued
over its cone from the centroid. Since two cubics that join C<sup>1</sup> along a segment join
C<sup>1</sup> along its whole line, the continued function is still C<sup>1</sup> on the whole
plane (of the triangle). `Location::side` tells whether the point is inside.

<b>Complexity.</b> Every operator takes constant time; the vector-valued overloads take time
linear in the number `M` of components.

\cgalHasModelsBegin
\cgalHasModels{`CGAL::Data_dependent_triangulation::Clough_tocher_spline_traits_2<K>` (planar triangles)}
\cgalHasModels{`CGAL::Data_dependent_triangulation::Clough_tocher_spline_traits_3<K>` (triangles in R<sup>3</sup>)}
\cgalHasModelsEnd

\sa `CGAL::Data_dependent_triangulation::Clough_tocher_interpolant_2`
\sa `CGAL::Data_dependent_triangulation::Clough_tocher_interpolant_3`
*/
class CloughTocherSplineTraits {
public:
  /// \name Types
  /// @{

  /*!
  The geometric kernel, a model of `Kernel`.
  */
  typedef unspecified_type Kernel;

  /*!
  The number type, `Kernel::FT`.
  */
  typedef unspecified_type FT;

  /*!
  The point type: `Kernel::Point_2` for planar triangles, `Kernel::Point_3` for triangles in
  R<sup>3</sup>.
  */
  typedef unspecified_type Point;

  /*!
  The vector type of gradients: `Kernel::Vector_2` or `Kernel::Vector_3`.
  */
  typedef unspecified_type Vector;

  /*!
  The ambient dimension, 2 or 3.
  */
  static const int dimension;

  /*!
  The 19 Bernstein-Bezier coefficients of the spline, `std::array<FT, 19>`, laid out as follows
  (indices of vertices modulo 3, `C` the centroid; see \ref fig_DDT_split "the figure of the split"
  in the user manual):

  | index      | domain point                              | meaning |
  |------------|-------------------------------------------|---------|
  | `i`        | `p_i`                                     | the value `f_i` at vertex `i` |
  | `3 + 2i`   | `(2 p_i + p_{i+1}) / 3`                   | `f_i + (p_{i+1} - p_i) * g_i / 3`: next to `p_i` towards `p_{i+1}` |
  | `4 + 2i`   | `(2 p_i + p_{i+2}) / 3`                   | `f_i + (p_{i+2} - p_i) * g_i / 3`: next to `p_i` towards `p_{i+2}` |
  | `9 + i`    | `(2 p_i + C) / 3`                         | next to `p_i` towards the centroid: `(c_i + c_{3+2i} + c_{4+2i}) / 3` |
  | `12 + k`   | `(p_{k+1} + p_{k+2} + C) / 3`             | middle of the edge opposite `p_k` (the centre of `T_k`): makes the cross-boundary derivative linear |
  | `15 + i`   | `(p_i + 2 C) / 3`                         | ring around the centroid, towards `p_i`: `(c_{9+i} + c_{12+(i+1)} + c_{12+(i+2)}) / 3` |
  | `18`       | `C`                                       | the centroid: `(c_15 + c_16 + c_17) / 3` |

  On micro-triangle `T_k = (p_a, p_b, C)`, `a = k+1`, `b = k+2`, the cubic has the ten
  coefficients `c_a, c_b, c_18` (corners), `c_{3+2a}, c_{4+2b}` (on the macro edge),
  `c_{9+a}, c_{15+a}, c_{9+b}, c_{15+b}` (on the interior edges) and `c_{12+k}` (centre).
  */
  typedef unspecified_type Coefficients;

  /*!
  `CGAL::Data_dependent_triangulation::Macro_triangle_location<FT>`: barycentric coordinates of a
  point, its micro-triangle and its side.
  */
  typedef unspecified_type Location;

  /*!
  `CGAL::Data_dependent_triangulation::Clough_tocher_jet<FT, Vector, dimension>`: value,
  gradient and Hessian at a point.
  */
  typedef unspecified_type Jet;

  /*!
  `std::array<std::array<FT, dimension>, dimension>`, the type of `Jet::hessian`.
  */
  typedef unspecified_type Hessian;

  /*!
  `CGAL::Data_dependent_triangulation::Thin_plate_energy_terms<FT>`: the energy as two rational
  numbers, `energy_times_area` and `squared_area`.
  */
  typedef unspecified_type Energy_terms;

  /// @}

  /// \name Functors
  /// @{

  /*!
  Constructs the Bezier coefficients of the element from values and gradients at the vertices.
  */
  class Construct_bezier_coefficients {
  public:
    /*!
    Returns the 19 coefficients (layout: `Coefficients`) of the spline that interpolates the values
    `f0, f1, f2` and the gradients `g0, g1, g2` at `p0, p1, p2`. The values and gradients of the
    spline at the vertices are `f_i` and `g_i` (in R<sup>3</sup>: the projection of `g_i` to the
    plane of the triangle; only that part enters), and every quadratic polynomial given with its
    exact gradients is reproduced exactly.
    \param p0,p1,p2 the vertices of the macro-triangle.
    \param f0,f1,f2 the values at `p0`, `p1`, `p2`.
    \param g0,g1,g2 the gradients at `p0`, `p1`, `p2`.
    \return the coefficients.
    \pre `p0`, `p1`, `p2` are not collinear.
    */
    Coefficients operator()(const Point& p0, const Point& p1, const Point& p2, const FT& f0,
                            const FT& f1, const FT& f2, const Vector& g0, const Vector& g1,
                            const Vector& g2) const;

    /*!
    Vector-valued data with `M` components (e.g. the coordinates of a parametric surface): the
    coefficients of each component, computed independently.
    \tparam M the number of components.
    \param p0,p1,p2 the vertices of the macro-triangle.
    \param f0,f1,f2 the values of the components at `p0`, `p1`, `p2`.
    \param g0,g1,g2 the gradients of the components at `p0`, `p1`, `p2`.
    \return the coefficients of each component.
    \pre `p0`, `p1`, `p2` are not collinear.
    */
    template <std::size_t M>
    std::array<Coefficients, M>
    operator()(const Point& p0, const Point& p1, const Point& p2, const std::array<FT, M>& f0,
               const std::array<FT, M>& f1, const std::array<FT, M>& f2,
               const std::array<Vector, M>& g0, const std::array<Vector, M>& g1,
               const std::array<Vector, M>& g2) const;
  };

  /*!
  Locates a point with respect to the macro-triangle and its split.
  */
  class Compute_macro_triangle_location {
  public:
    /*!
    Returns the barycentric coordinates of `q` with respect to `(p0, p1, p2)` (in R<sup>3</sup>,
    of the orthogonal projection of `q` onto the triangle's plane), the index `k` of the
    micro-triangle used to evaluate at `q` (the one opposite the smallest barycentric coordinate;
    the lowest index on ties, where the pieces agree), the barycentric coordinates with respect to
    `T_k`, and the side of `q`. The side is decided exactly for planar triangles with a kernel
    with exact predicates; in R<sup>3</sup> it is the sign of the computed barycentric
    coordinates, exact when `FT` is exact.
    `q` may lie outside the triangle.
    \param p0,p1,p2 the vertices of the macro-triangle.
    \param q the query point; it may lie outside the triangle (in R<sup>3</sup>, off its plane).
    \return the location of `q`.
    \pre `p0`, `p1`, `p2` are not collinear.
    */
    Location operator()(const Point& p0, const Point& p1, const Point& p2, const Point& q) const;
  };

  /*!
  Value, gradient and Hessian of the spline at a point, in one evaluation.
  */
  class Compute_jet {
  public:
    /*!
    Returns value, gradient and Hessian at the point that `location` describes; `location` must
    have been computed by `Compute_macro_triangle_location` for the same triangle (this is not
    checked). Use this overload to evaluate several coefficient vectors at one point. In
    R<sup>3</sup> the gradient lies in the triangle's plane and the Hessian is the tangential
    Hessian, a 3 x 3 matrix in ambient coordinates whose normal row and column vanish.
    \param p0,p1,p2 the vertices of the macro-triangle.
    \param c the coefficients of the spline on this triangle (from `Construct_bezier_coefficients`).
    \param location the location of the query point, from `Compute_macro_triangle_location` for this
    triangle.
    \return value, gradient and Hessian.
    */
    Jet operator()(const Point& p0, const Point& p1, const Point& p2, const Coefficients& c,
                   const Location& location) const;

    /*!
    Same at `q`, located first.
    \param p0,p1,p2 the vertices of the macro-triangle.
    \param c the coefficients of the spline on this triangle (from `Construct_bezier_coefficients`).
    \param q the query point; it may lie outside the triangle (in R<sup>3</sup>, off its plane).
    \return value, gradient and Hessian at `q`.
    \pre `p0`, `p1`, `p2` are not collinear.
    */
    Jet operator()(const Point& p0, const Point& p1, const Point& p2, const Coefficients& c,
                   const Point& q) const;
  };

  /*!
  Value of the spline at a point.
  */
  class Compute_value {
  public:
    /*!
    Returns the value at the point that `location` describes (see `Compute_jet`).
    \param p0,p1,p2 the vertices of the macro-triangle.
    \param c the coefficients of the spline on this triangle (from `Construct_bezier_coefficients`).
    \param location the location of the query point, from `Compute_macro_triangle_location` for this
    triangle.
    \return the value.
    */
    FT operator()(const Point& p0, const Point& p1, const Point& p2, const Coefficients& c,
                  const Location& location) const;

    /*!
    Returns the value at `q`.
    \param p0,p1,p2 the vertices of the macro-triangle.
    \param c the coefficients of the spline on this triangle (from `Construct_bezier_coefficients`).
    \param q the query point; it may lie outside the triangle (in R<sup>3</sup>, off its plane).
    \return the value at `q`.
    \pre `p0`, `p1`, `p2` are not collinear.
    */
    FT operator()(const Point& p0, const Point& p1, const Point& p2, const Coefficients& c,
                  const Point& q) const;

    /*!
    Vector-valued data: the value of each component at `q` (located once).
    \tparam M the number of components.
    \param p0,p1,p2 the vertices of the macro-triangle.
    \param c the coefficients of each component.
    \param q the query point; it may lie outside the triangle (in R<sup>3</sup>, off its plane).
    \return the value of each component at `q`.
    \pre `p0`, `p1`, `p2` are not collinear.
    */
    template <std::size_t M>
    std::array<FT, M> operator()(const Point& p0, const Point& p1, const Point& p2,
                                 const std::array<Coefficients, M>& c, const Point& q) const;
  };

  /*!
  Gradient of the spline at a point.
  */
  class Compute_gradient {
  public:
    /*!
    Returns the gradient at `q`; in R<sup>3</sup> it lies in the triangle's plane.
    \param p0,p1,p2 the vertices of the macro-triangle.
    \param c the coefficients of the spline on this triangle (from `Construct_bezier_coefficients`).
    \param q the query point; it may lie outside the triangle (in R<sup>3</sup>, off its plane).
    \return the gradient at `q`.
    \pre `p0`, `p1`, `p2` are not collinear.
    */
    Vector operator()(const Point& p0, const Point& p1, const Point& p2, const Coefficients& c,
                      const Point& q) const;
  };

  /*!
  Hessian of the spline at a point.
  */
  class Compute_hessian {
  public:
    /*!
    Returns the Hessian at `q` (in R<sup>3</sup>, the tangential Hessian in ambient coordinates).
    It is linear on each micro-triangle and in general jumps across the interior edges: the
    spline is C<sup>1</sup>, not C<sup>2</sup>.
    \param p0,p1,p2 the vertices of the macro-triangle.
    \param c the coefficients of the spline on this triangle (from `Construct_bezier_coefficients`).
    \param q the query point; it may lie outside the triangle (in R<sup>3</sup>, off its plane).
    \return the Hessian at `q`.
    \pre `p0`, `p1`, `p2` are not collinear.
    */
    Hessian operator()(const Point& p0, const Point& p1, const Point& p2, const Coefficients& c,
                       const Point& q) const;
  };

  /*!
  The thin-plate energy as two rational numbers.
  */
  class Compute_thin_plate_energy_terms {
  public:
    /*!
    Returns `energy_times_area` and `squared_area` of the spline with coefficients `c`, where the
    energy is the integral of `s_uu^2 + 2 s_uv^2 + s_vv^2` over the triangle in an orthonormal
    frame `(u, v)` of its plane, and `area` is the triangle's area. Both numbers are rational
    functions of the input (no square root, also in R<sup>3</sup>), hence exact with an exact
    kernel; the energy is `energy_times_area / sqrt(squared_area)`.
    \param p0,p1,p2 the vertices of the macro-triangle.
    \param c the coefficients of the spline on this triangle (from `Construct_bezier_coefficients`).
    \return the two terms of the energy.
    \pre `p0`, `p1`, `p2` are not collinear.
    */
    Energy_terms operator()(const Point& p0, const Point& p1, const Point& p2,
                            const Coefficients& c) const;

    /*!
    Vector-valued data: the sum of the components' energies (`energy_times_area` summed,
    `squared_area` of the triangle).
    \tparam M the number of components.
    \param p0,p1,p2 the vertices of the macro-triangle.
    \param c the coefficients of each component.
    \return the two terms of the summed energy.
    \pre `p0`, `p1`, `p2` are not collinear.
    */
    template <std::size_t M>
    Energy_terms operator()(const Point& p0, const Point& p1, const Point& p2,
                            const std::array<Coefficients, M>& c) const;
  };

  /*!
  The thin-plate energy as a number.
  */
  class Compute_thin_plate_energy {
  public:
    /*!
    Returns the thin-plate energy of the spline (see `Compute_thin_plate_energy_terms`). For a
    planar triangle the area is rational, so the result is exact with an exact kernel. In
    R<sup>3</sup> the area is a square root, taken with `CGAL::approximate_sqrt()`: exact only
    when `FT` has an exact square root; compare `Compute_thin_plate_energy_terms` instead to
    decide exactly.
    \param p0,p1,p2 the vertices of the macro-triangle.
    \param c the coefficients of the spline on this triangle (from `Construct_bezier_coefficients`).
    \return the energy.
    \pre `p0`, `p1`, `p2` are not collinear.
    */
    FT operator()(const Point& p0, const Point& p1, const Point& p2, const Coefficients& c) const;

    /*!
    Vector-valued data: the sum of the components' energies.
    \tparam M the number of components.
    \param p0,p1,p2 the vertices of the macro-triangle.
    \param c the coefficients of each component.
    \return the summed energy.
    \pre `p0`, `p1`, `p2` are not collinear.
    */
    template <std::size_t M>
    FT operator()(const Point& p0, const Point& p1, const Point& p2,
                  const std::array<Coefficients, M>& c) const;
  };

  /*!
  The thin-plate energy of each cubic piece.
  */
  class Compute_micro_triangle_energies {
  public:
    /*!
    Returns the energies of the three cubic pieces: component `k` is the integral over
    micro-triangle `T_k = (p_{k+1}, p_{k+2}, C)`. They sum to the energy of the element (up to
    the rounding of the division by the area; exactly in 2D with an exact kernel).
    \param p0,p1,p2 the vertices of the macro-triangle.
    \param c the coefficients of the spline on this triangle (from `Construct_bezier_coefficients`).
    \return the energies of the pieces on `T_0`, `T_1`, `T_2`.
    \pre `p0`, `p1`, `p2` are not collinear.
    */
    std::array<FT, 3> operator()(const Point& p0, const Point& p1, const Point& p2,
                                 const Coefficients& c) const;
  };

  /// @}

  /// \name Access to the functors
  /// @{

  /// \returns a `Construct_bezier_coefficients` object.
  Construct_bezier_coefficients construct_bezier_coefficients_object() const;
  /// \returns a `Compute_macro_triangle_location` object.
  Compute_macro_triangle_location compute_macro_triangle_location_object() const;
  /// \returns a `Compute_jet` object.
  Compute_jet compute_jet_object() const;
  /// \returns a `Compute_value` object.
  Compute_value compute_value_object() const;
  /// \returns a `Compute_gradient` object.
  Compute_gradient compute_gradient_object() const;
  /// \returns a `Compute_hessian` object.
  Compute_hessian compute_hessian_object() const;
  /// \returns a `Compute_thin_plate_energy_terms` object.
  Compute_thin_plate_energy_terms compute_thin_plate_energy_terms_object() const;
  /// \returns a `Compute_thin_plate_energy` object.
  Compute_thin_plate_energy compute_thin_plate_energy_object() const;
  /// \returns a `Compute_micro_triangle_energies` object.
  Compute_micro_triangle_energies compute_micro_triangle_energies_object() const;

  /// @}
};

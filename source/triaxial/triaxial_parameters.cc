#include <rockcut/parameters/declare_entry.h>
#include <rockcut/parameters/input_error.h>
#include <rockcut/parameters/units.h>
#include <rockcut/triaxial/triaxial_parameters.h>

namespace rockcut
{
  namespace triaxial
  {
    void
    TriaxialParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Triaxial test");
      declare_entry(
        prm,
        "Confinements",
        "0 MPa",
        Patterns::List(
          units::QuantityPattern(units::Quantity::pressure, 0, 1e10),
          1,
          100,
          ","),
        "Confining pressures of the tests, a comma-separated list of "
        "stresses with units (e.g. '0 MPa, 10 MPa, 3000 psi'), compression "
        "positive. Each test applies its confinement hydrostatically, then "
        "raises the axial strain at constant lateral stress.");
      declare_entry(prm,
                    "Maximum axial strain",
                    "0.01",
                    Patterns::Double(1e-6, 0.5),
                    "Axial strain at the end of each test, measured from "
                    "the confined state, compression positive. "
                    "Dimensionless.");
      declare_entry(prm,
                    "Axial strain steps",
                    "400",
                    Patterns::Integer(1, 1000000),
                    "Equal axial strain increments of each test. No unit.");
      declare_entry(
        prm,
        "Characteristic length",
        "1 mm",
        units::QuantityPattern(units::Quantity::length, 0, 10, true),
        "Length over which the material point spreads the fracture energy "
        "of the damage (the crack-band width L_e of the damage evolution; a "
        "finite element run uses each cell's size instead). The default is "
        "an ASSUMED shear-band width of a few grain sizes; a length so large "
        "that the softening snaps back makes the run fail. Unit: length.");
      declare_entry(
        prm,
        "Method",
        "material point",
        Patterns::Selection("material point|finite element"),
        "How each test is simulated: 'material point' drives one point of "
        "the rock law along the triaxial path; 'finite element' loads a 3D "
        "cylinder meshed with hexahedra (confining pressure on the mantle, "
        "frictionless platens, axial shortening prescribed on the top) "
        "with the Newton solver, material and linear solver of the cutting "
        "runs, and reports volume averages. Both start from the "
        "hydrostatically confined state.");
      declare_entry(
        prm,
        "Specimen diameter",
        "25.4 mm",
        units::QuantityPattern(units::Quantity::length, 0, 10, true),
        "Diameter of the FE cylinder (Method = finite element). "
        "The default is the 1 in core of the usual rock "
        "triaxial cell. Unit: length.");
      declare_entry(
        prm,
        "Specimen length",
        "50.8 mm",
        units::QuantityPattern(units::Quantity::length, 0, 10, true),
        "Length of the FE cylinder (Method = finite element), "
        "2:1 to the diameter by default as ISRM suggests. "
        "Unit: length.");
      declare_entry(prm,
                    "Specimen refinements",
                    "1",
                    Patterns::Integer(1, 5),
                    "Global refinements of the FE cylinder's 10-cell coarse "
                    "mesh (Method = finite element); at least 1, so that the "
                    "axis has nodes to pin. No unit.");
      prm.leave_subsection();
    }

    void
    TriaxialParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Triaxial test");
      confinements.clear();
      for (const std::string &item :
           Utilities::split_string_list(prm.get("Confinements"), ','))
        confinements.push_back(
          units::parse_quantity(item, units::Quantity::pressure));
      max_axial_strain = prm.get_double("Maximum axial strain");
      n_steps          = prm.get_integer("Axial strain steps");
      characteristic_length =
        units::parse_quantity(prm.get("Characteristic length"),
                              units::Quantity::length);
      method               = prm.get("Method") == "finite element" ?
                               TriaxialMethod::finite_element :
                               TriaxialMethod::material_point;
      specimen_diameter    = units::parse_quantity(prm.get("Specimen diameter"),
                                                units::Quantity::length);
      specimen_length      = units::parse_quantity(prm.get("Specimen length"),
                                              units::Quantity::length);
      specimen_refinements = prm.get_integer("Specimen refinements");
      prm.leave_subsection();
    }
  } // namespace triaxial
} // namespace rockcut

"""An independent implementation, for the tests, of the generalized friction
law of Roy, Luding & Weinhart, New J. Phys. 19 (2017) 043014, Eq. (comprheo),
written from the paper (not from src/rheologyCore), with its appendix values:

    mu = mu_I(I) f_g(pg*) f_q(I) f_c(Bo) f_p(p*)
    mu_I = mu_o + (mu_inf - mu_o)/(1 + I_o/I)
    f_p  = 1 - (p*/p_o*)^beta,   f_g = 1 - a' exp(-pg*/pg_o*)
    f_q  = 1 - exp(-(I/I*)^alpha_1),   f_c = 1 + a Bo
    I = gammaDot d/sqrt(p/rho), p* = p d/k, pg* = p/(rho d g),
    Bo = f_c_max/(p d^2), f_c_max = 2 pi (d/2) sigma cos(theta)

gammaDot is the paper's: half the engineering shear rate du/dy.
"""
import math

APPENDIX = dict(mu_o=0.16, mu_inf=0.40, I_o=0.07, beta=0.50, pStar_o=0.90,
                aPrime=0.75, pgStar_o=2.30, alpha_1=0.48, IStar=4.85e-5,
                a=1.47)
# the entries of a granularCoefficients dictionary that the law reads
COEFFICIENT_KEYS = ("mu_o", "mu_inf", "I_o", "beta", "pStar_o", "aPrime",
                    "pgStar_o", "alpha_1", "IStar", "a")


def read_coefficients(path, program):
    """A granularCoefficients dictionary as friction()'s dict c (every key
    of the law; a missing one stops PROGRAM with an error that names the
    file and the key)."""
    import foamFields
    values = foamFields.read_dict_scalars(path)
    missing = [k for k in COEFFICIENT_KEYS if k not in values]
    if missing:
        raise SystemExit("%s: %s: no entry %s (a granularCoefficients "
                         "dictionary has %s)" % (program, path, ", ".join(missing),
                                                 ", ".join(COEFFICIENT_KEYS)))
    return {k: values[k] for k in COEFFICIENT_KEYS}


def capillary_force(sigma, contact_angle_deg, d):
    return 2.0*math.pi*(0.5*d)*sigma*math.cos(math.radians(contact_angle_deg))


class Material:
    def __init__(self, d, rho, k, g, fcmax):
        self.d, self.rho, self.k, self.g, self.fcmax = d, rho, k, g, fcmax

    def numbers(self, gamma_dot_paper, p):
        """(I, p*, pg*, Bo) at the paper's shear rate and pressure p > 0."""
        I = gamma_dot_paper*self.d/math.sqrt(p/self.rho)
        return (I, p*self.d/self.k, p/(self.rho*self.d*self.g),
                self.fcmax/(p*self.d**2))


def friction(I, pStar, pgStar, Bo, c=APPENDIX, softness=True,
             smallPressure=True, creep=True, cohesion=True):
    mu = c["mu_o"] + (c["mu_inf"] - c["mu_o"])/(1.0 + c["I_o"]/I)
    if softness:
        mu *= 1.0 - (pStar/c["pStar_o"])**c["beta"]
    if smallPressure:
        mu *= 1.0 - c["aPrime"]*math.exp(-pgStar/c["pgStar_o"])
    if creep:
        mu *= 1.0 - math.exp(-(I/c["IStar"])**c["alpha_1"])
    if cohesion:
        mu *= 1.0 + c["a"]*Bo
    return mu

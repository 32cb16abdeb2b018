#!/usr/bin/python3
# Reference values of the law-zoo tests (tests/laws/{rabinovich,lambert,weigert,soulie,mikami}.test.cpp).
# Each formula is written fresh from the published equation (see docs/laws/<law>.md), in its
# PRINTED form where the kernel uses a rearranged one, and evaluated with mpmath at 30 digits.
# Run: /usr/bin/python3 docs/laws/zoo_reference_values.py [CAPILLARY_BINARY]
# The law list comes from `capillary laws` (JSON; the binary is build/examples/cli/capillary
# unless given): every registered law and rupture criterion with a formula here is evaluated,
# the registered ones without (their references are in their own tests) are listed, and a
# formula here for a name that is not registered is an error.
# Independent evaluations of the published formulas (written fresh from the equations, not from
# the C++ kernels). mpmath at 30 digits so the reference itself is exact to double precision.
import json
import pathlib
import subprocess
import sys

from mpmath import mp, mpf, sqrt, sin, cos, asin, log, exp, pi
mp.dps = 30
deg = pi/180
def harm(r1, r2): return 2*r1*r2/(r1+r2)

def rabinovich(R, H, V, g, th):
    # Eq. 20 in its printed form d = H/2 (-1 + sqrt(1 + 2V/(pi R H^2))), Eq. A3, Eq. 19
    d = H/2*(-1 + sqrt(1 + 2*V/(pi*R*H**2)))
    al = sqrt(H/R*(-1 + sqrt(1 + 2*V/(pi*R*H**2))))
    return 2*pi*R*g*cos(th)/(1 + H/(2*d)) + 2*pi*R*g*sin(al)*sin(th+al)

def weigert(R, a, V, g, th):
    D = 2*R
    Ca = 1 + 6*a/D; Ct = 1 + mpf('1.1')*sin(th)
    b = asin((V/(mpf('0.12')*Ca*Ct*D**3))**(mpf(1)/4))
    r1 = (D*(1-cos(b)) + a)/(2*cos(b+th))
    r2 = D/2*sin(b) - r1*(1 - sin(b+th))
    dp = g*(1/r1 - 1/r2)
    return pi/4*D**2*sin(b)**2*dp + g*pi*D*sin(b)*sin(b+th)

def soulie(r1, r2, D, V, g, th):
    R1, R2 = min(r1, r2), max(r1, r2)
    v = V/R2**3
    a = mpf('-1.1')*v**mpf('-0.53')
    b = (mpf('-0.148')*log(v) - mpf('0.96'))*th**2 - mpf('0.0082')*log(v) + mpf('0.48')
    c = mpf('0.0018')*log(v) + mpf('0.078')
    return pi*g*sqrt(R1*R2)*(c + exp(a*D/R2 + b))

def mikami(R, h, V, g, th):
    v = V/R**3
    A = mpf('-1.1')*v**mpf('-0.53')
    B = (mpf('-0.34')*log(v) - mpf('0.96'))*th**2 - mpf('0.019')*log(v) + mpf('0.48')
    C = mpf('0.0042')*log(v) + mpf('0.078')
    return pi*R*g*(exp(A*h/R + B) + C)

def mikami_log10(R, h, V, g, th):
    # the same regression with log10 in place of ln (Soulie et al.'s reading)
    v = V/R**3
    l = log(v)/log(10)
    A = mpf('-1.1')*v**mpf('-0.53')
    B = (mpf('-0.34')*l - mpf('0.96'))*th**2 - mpf('0.019')*l + mpf('0.48')
    C = mpf('0.0042')*l + mpf('0.078')
    return pi*R*g*(exp(A*h/R + B) + C)

def mikami_rupture(R, V, th):
    return R*(mpf('0.62')*th + mpf('0.99'))*(V/R**3)**mpf('0.34')

def lambert(R, H, V, g, th):
    # Lambert 2008 Eq. 65 with Rabinovich's Eq. 20 for d
    d = H/2*(-1 + sqrt(1 + 2*V/(pi*R*H**2)))
    return 2*pi*R*g*cos(th)/(1 + H/(2*d))

def toroidal_nested(R, h, V, g, th):
    return 2*pi*R*g*cos(th)/(1 + 1/(sqrt(1 + 2*V/(pi*R*h**2)) - 1))

m = mpf
# (law or criterion name as registered, case name) -> value
cases = {
 ('rabinovich', 'rab1'): rabinovich(m('1e-3'), m('0.2e-3'), m('1e-10'), m('0.072'), 0*deg),
 ('rabinovich', 'rab2'): rabinovich(harm(m('1e-3'), m('1.25e-3')), m('0.3e-3'), m('5e-11'), m('0.072'), 20*deg),
 ('rabinovich', 'rab3'): rabinovich(harm(m('1.1e-3'), m('1e-3')), m('0.01e-3'), m('2e-11'), m('0.05'), 40*deg),
 ('rabinovich', 'rab_wall'): rabinovich(2*m('1e-3'), m('0.1e-3'), m('5e-11'), m('0.072'), 20*deg),
 ('weigert', 'wei1'): weigert(m('1e-3'), m('0.05e-3'), m('1e-11'), m('0.072'), 0*deg),
 ('weigert', 'wei2'): weigert(harm(m('1e-3'), m('1.25e-3')), m('0.1e-3'), m('5e-11'), m('0.072'), 20*deg),
 ('weigert', 'wei3'): weigert(m('1e-3'), m('0'), m('1e-12'), m('0.05'), 40*deg),
 ('weigert', 'wei_wall'): weigert(2*m('1e-3'), m('0.1e-3'), m('5e-11'), m('0.072'), 20*deg),
 ('soulie', 'sou1'): soulie(m('1e-3'), m('1e-3'), m('0.05e-3'), m('1e-11'), m('0.072'), 0*deg),
 ('soulie', 'sou2'): soulie(m('1e-3'), m('2e-3'), m('0.1e-3'), m('5e-11'), m('0.072'), 20*deg),
 ('soulie', 'sou3'): soulie(m('0.5e-3'), m('2e-3'), m('0'), m('1e-12'), m('0.05'), 40*deg),
 ('soulie', 'sou_wall'): soulie(2*m('1e-3'), 2*m('1e-3'), m('0.1e-3'), m('5e-11'), m('0.072'), 20*deg),
 ('mikami', 'mik1'): mikami(m('1e-3'), m('0.05e-3'), m('1e-11'), m('0.072'), 0*deg),
 ('mikami', 'mik2'): mikami(harm(m('1e-3'), m('1.25e-3')), m('0.1e-3'), m('5e-11'), m('0.072'), 20*deg),
 ('mikami', 'mik3'): mikami(m('1e-3'), m('0'), m('1e-12'), m('0.05'), 40*deg),
 ('mikami', 'mik_wall'): mikami(2*m('1e-3'), m('0.1e-3'), m('5e-11'), m('0.072'), 20*deg),
 ('mikami', 'mik10_1'): mikami_log10(m('1e-3'), m('0.05e-3'), m('1e-11'), m('0.072'), 20*deg),
 ('mikami', 'mik10_2'): mikami_log10(m('1e-3'), m('0'), m('1e-13'), m('0.072'), 50*deg),
 ('mikami', 'mik_c2'): mikami(m('1e-3'), m('0'), m('1e-13'), m('0.072'), 50*deg),
 ('mikami', 'mikr1'): mikami_rupture(m('1e-3'), m('1e-12'), 0*deg),
 ('mikami', 'mikr2'): mikami_rupture(harm(m('1e-3'), m('1.25e-3')), m('5e-11'), 20*deg),
 ('mikami', 'mikr_wall'): mikami_rupture(2*m('1e-3'), m('5e-11'), 20*deg),
 ('lambert', 'lam1'): lambert(m('1e-3'), m('0.05e-3'), m('1e-11'), m('0.072'), 20*deg),
 ('toroidal', 'tor_l0'): toroidal_nested(m('1e-3'), m('0.05e-3'), m('1e-11'), m('0.072'), 20*deg),
}


def registered(binary):
    out = subprocess.run([str(binary), "laws"], check=True, capture_output=True, text=True).stdout
    j = json.loads(out)
    return [law["name"] for law in j["laws"]], [c["name"] for c in j["rupture_criteria"]]


binary = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else
                      pathlib.Path(__file__).resolve().parents[2] / "build/examples/cli/capillary")
laws, criteria = registered(binary)
names = set(laws) | set(criteria)
stale = sorted({law for law, _ in cases} - names)
if stale:
    sys.exit(f"zoo_reference_values.py: formulas for names that `capillary laws` does not list: {stale}")
for name in laws + [c for c in criteria if c not in laws]:
    for (law, k), v in cases.items():
        if law == name:
            print(k, mp.nstr(v, 17))
print("# registered, no formula here:", ", ".join(n for n in laws + criteria if n not in {law for law, _ in cases}))

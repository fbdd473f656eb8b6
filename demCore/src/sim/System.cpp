#include "demcore/sim/System.hpp"
#include "rheologyCore.H"
#include <cmath>

namespace demcore
{

System::System(ParticleSet particles, std::shared_ptr<const Domain> domain,
               ContactLaw law, ContactLaw wallLaw, Settings settings)
    : p_(std::move(particles)), domain_(std::move(domain)), law_(std::move(law)),
      wallLaw_(std::move(wallLaw)), s_(settings)
{
    double rmax = 0.0;
    for (double r : p_.radius) rmax = std::max(rmax, r);
    domain_->checkRange(2.0*rmax + std::max(law_.interactionRange(), wallLaw_.interactionRange()) + s_.skin);
}

void System::initialise()
{
    rebuild();
    computeForces(false);
}

void System::rebuild()
{
    const long n = long(p_.size());
    auto& pairs = list_.pairs();
    auto& walls = list_.wallPairs();
    const bool listed = list_.covers(p_.size());
    #pragma omp parallel for num_threads(s_.threads) schedule(static)
    for (long i = 0; i < n; ++i)
    {
        const Image m = domain_->wrap(p_.x[i]);
        if (m.pureTranslation()) continue;
        // a rotation through a periodic face: turn velocities, forces and
        // the histories kept in i's frame with it
        p_.v[i] = m.rotate(p_.v[i]);
        p_.w[i] = m.rotate(p_.w[i]);
        p_.f[i] = m.rotate(p_.f[i]);
        p_.t[i] = m.rotate(p_.t[i]);
        if (listed)
        {
            for (std::size_t o = list_.firstBegin(i); o < list_.firstBegin(i + 1); ++o)
            {
                pairs[o].h.slide = m.rotate(pairs[o].h.slide);
                pairs[o].h.roll = m.rotate(pairs[o].h.roll);
            }
            for (std::size_t o = list_.wallBegin(i); o < list_.wallBegin(i + 1); ++o)
            {
                walls[o].h.slide = m.rotate(walls[o].h.slide);
                walls[o].h.roll = m.rotate(walls[o].h.roll);
            }
        }
    }
    const double range = std::max(law_.interactionRange(), wallLaw_.interactionRange()) + s_.skin;
    list_.build(p_, *domain_, range, s_.threads);
    // records are indexed by the new list: start from zero (the kernel
    // skips clearing records that are already clear)
    pf_.assign(list_.pairs().size(), PairForce{});
    wf_.assign(list_.wallPairs().size(), PairForce{});
    forceRebuild_ = false;
}

void System::computeForces(bool kick)
{
    pf_.resize(list_.pairs().size());
    wf_.resize(list_.wallPairs().size());
    const bool t = law_.hasTangential(), r = law_.hasRollingOrTorsion(), b = law_.adhesive();
    if (b)
    {
        if (r) computeForcesAs<true, true, true>(kick);
        else if (t) computeForcesAs<true, false, true>(kick);
        else computeForcesAs<false, false, true>(kick);
    }
    else
    {
        if (r) computeForcesAs<true, true, false>(kick);
        else if (t) computeForcesAs<true, false, false>(kick);
        else computeForcesAs<false, false, false>(kick);
    }
}

template<bool Tangential, bool RollTorsion, bool Bridge>
void System::computeForcesAs(bool kick)
{
    const double h = 0.5*s_.dt;
    const Image* images = domain_->images().data();
    NeighbourList::Pair* pairs = list_.pairs().data();
    NeighbourList::WallPair* wallPairs = list_.wallPairs().data();
    const auto& walls = domain_->walls();
    PairForce* pf = pf_.data();
    PairForce* wf = wf_.data();
    const double dt = s_.dt;
    const double rangeP = law_.interactionRange();
    const double rangeW = wallLaw_.interactionRange();
    const long n = long(p_.size());
    const Vec3* x = p_.x.data();
    const Vec3* v = p_.v.data();
    const Vec3* w = p_.w.data();
    const double* R = p_.radius.data();
    const std::int8_t* kind = p_.kind.data();
    Vec3* force = p_.f.data();
    Vec3* torque = p_.t.data();
    const Vec3 g = s_.gravity;

    #pragma omp parallel num_threads(s_.threads)
    {
        // pass 1: pairs by their first particle, walls; sums on i
        #pragma omp for schedule(static)
        for (long i = 0; i < n; ++i)
        {
            const bool freeI = kind[i] == Free;
            Vec3 F = freeI ? p_.mass[i]*g : Vec3{}, T;
            const Vec3 xi = x[i], vi = v[i], wi = w[i];
            const double Ri = R[i];
            const std::size_t kEnd = list_.firstBegin(std::size_t(i) + 1);
            for (std::size_t k = list_.firstBegin(std::size_t(i)); k < kEnd; ++k)
            {
                NeighbourList::Pair& q = pairs[k];
                const int j = q.j;
                Vec3 xj = x[j], vj = v[j], wj = w[j];
                if (q.image != 0)
                {
                    const Image& m = images[q.image];
                    xj = m.apply(xj);
                    vj = m.rotate(vj);
                    wj = m.rotate(wj);
                }
                const Vec3 d = xi - xj;
                const double sumR = Ri + R[j];
                const double reach = sumR + rangeP;
                const double dist2 = norm2(d);
                PairForce& out = pf[k];
                if (dist2 >= reach*reach)
                {
                    // out of reach: the contact (or bridge) is over
                    if (out.flags) out = PairForce{};
                    if (q.h.bridge || q.h.slide.x != 0.0 || q.h.slide.y != 0.0 || q.h.slide.z != 0.0
                        || (RollTorsion && (norm2(q.h.roll) != 0.0 || q.h.twist != 0.0)))
                        q.h = ContactHistory{};
                    continue;
                }
                if constexpr (Bridge)
                {
                    // apart and without a bridge: nothing acts (a bridge
                    // forms only on contact)
                    if (q.h.bridge == 0 && dist2 > sumR*sumR)
                    {
                        if (out.flags) out = PairForce{};
                        if (Tangential && (q.h.slide.x != 0.0 || q.h.slide.y != 0.0 || q.h.slide.z != 0.0))
                            q.h = ContactHistory{};
                        continue;
                    }
                }
                ContactKinematics c;
                const double dist = std::sqrt(dist2);
                c.n = (1.0/dist)*d;
                c.overlap = sumR - dist;
                c.leverI = Ri - 0.5*c.overlap;
                c.leverJ = R[j] - 0.5*c.overlap;
                c.vRel = vi - vj - cross(c.leverI*wi + c.leverJ*wj, c.n);
                c.vn = dot(c.vRel, c.n);
                c.vt = c.vRel - c.vn*c.n;
                c.dt = dt;
                if constexpr (Bridge)
                {
                    if (q.rBridge == 0.0) q.rBridge = granular::rheology::effectiveRadius(Ri, R[j]);
                    c.rBridge = q.rBridge;
                }
                if constexpr (RollTorsion)
                {
                    c.omegaRel = wi - wj;
                    c.rRoll = Ri*R[j]/sumR;
                }
                const ContactForce cf = law_.evaluateAs<Tangential, RollTorsion, Bridge>(c, q.h);
                out.f = cf.force;
                out.tj = cf.torqueJ;
                out.image = q.image;
                out.flags = std::int8_t((cf.interacting ? 1 : 0) | (cf.bridge ? 2 : 0));
                F += cf.force;
                T += cf.torqueI;
            }
            if (freeI)
            {
                const std::size_t wEnd = list_.wallBegin(std::size_t(i) + 1);
                for (std::size_t k = list_.wallBegin(std::size_t(i)); k < wEnd; ++k)
                {
                    NeighbourList::WallPair& q = wallPairs[k];
                    const Wall& wall = walls[q.wall];
                    ContactKinematics c;
                    const double dist = wall.distance(xi, c.n);
                    PairForce& out = wf[k];
                    if (dist - Ri >= rangeW)
                    {
                        q.h = ContactHistory{};
                        out = PairForce{};
                        continue;
                    }
                    c.overlap = Ri - dist;
                    c.leverI = Ri - 0.5*c.overlap;
                    const Vec3 point = xi - c.leverI*c.n;
                    c.vRel = vi - c.leverI*cross(wi, c.n) - wall.velocity(point);
                    c.vn = dot(c.vRel, c.n);
                    c.vt = c.vRel - c.vn*c.n;
                    c.omegaRel = wi - wall.angularVelocity(point);
                    c.rBridge = Ri;
                    c.rRoll = Ri;
                    c.dt = dt;
                    const ContactForce cf = wallLaw_.evaluate(c, q.h);
                    out.f = cf.force;
                    out.tj = Vec3{};
                    out.flags = std::int8_t((cf.interacting ? 1 : 0) | (cf.bridge ? 2 : 0));
                    F += cf.force;
                    T += cf.torqueI;
                }
            }
            force[i] = F;
            torque[i] = T;
        }

        // pass 2: the records of the pairs where i is the second particle
        const std::int32_t* jl = list_.secondPairs().data();
        #pragma omp for schedule(static)
        for (long i = 0; i < n; ++i)
        {
            if (kind[i] != Free) { force[i] = Vec3{}; torque[i] = Vec3{}; continue; }
            Vec3 F = force[i], T = torque[i];
            const std::size_t sEnd = list_.secondBegin(std::size_t(i) + 1);
            for (std::size_t s = list_.secondBegin(std::size_t(i)); s < sEnd; ++s)
            {
                const std::size_t k = std::size_t(jl[s]);
                const PairForce& r = pf[k];
                if (r.image != 0)
                {
                    const Image& m = images[r.image];
                    F -= m.rotateBack(r.f);
                    T += m.rotateBack(r.tj);
                }
                else
                {
                    F -= r.f;
                    T += r.tj;
                }
            }
            force[i] = F;
            torque[i] = T;
            if (kick)
            {
                p_.v[i] += (h*p_.invMass[i])*F;
                p_.w[i] += (h*p_.invInertia[i])*T;
            }
        }
    }
}

void System::step()
{
    const double dt = s_.dt, h = 0.5*dt;
    const long n = long(p_.size());
    const double Om = s_.rotationRate;
    const double c = std::cos(Om*dt), s = std::sin(Om*dt);
    const bool listed = list_.covers(p_.size()) && !forceRebuild_;
    double maxDisp2 = 0.0;
    // first half-kick and drift, and the largest displacement since the build
    #pragma omp parallel for num_threads(s_.threads) schedule(static) reduction(max:maxDisp2)
    for (long i = 0; i < n; ++i)
    {
        if (p_.kind[i] == Free)
        {
            p_.v[i] += (h*p_.invMass[i])*p_.f[i];
            p_.w[i] += (h*p_.invInertia[i])*p_.t[i];
            p_.x[i] += dt*p_.v[i];
        }
        else if (p_.kind[i] == FixedMoving)
        {
            const Vec3 xo = p_.x[i];
            p_.x[i] = {c*xo.x - s*xo.y, s*xo.x + c*xo.y, xo.z};
            p_.v[i] = {-Om*p_.x[i].y, Om*p_.x[i].x, 0.0};
            p_.w[i] = {0.0, 0.0, Om};
        }
        else continue;
        if (listed) maxDisp2 = std::max(maxDisp2, norm2(p_.x[i] - list_.reference(std::size_t(i))));
    }
    const double half = 0.5*s_.skin;
    if (!listed || maxDisp2 > half*half) rebuild();
    computeForces(true); // with the second half-kick
    time_ += dt;
    ++step_;
}

std::size_t System::contacts() const
{
    std::size_t c = 0;
    const auto& pairs = list_.pairs();
    for (std::size_t k = 0; k < pf_.size() && k < pairs.size(); ++k)
    {
        if (!(pf_[k].flags & 1)) continue;
        const Vec3 d = p_.x[pairs[k].i] - imagePosition(pairs[k]);
        const double r = p_.radius[pairs[k].i] + p_.radius[pairs[k].j];
        c += norm2(d) < r*r;
    }
    Vec3 n;
    for (std::size_t k = 0; k < wf_.size() && k < list_.wallPairs().size(); ++k)
    {
        if (!(wf_[k].flags & 1)) continue;
        const auto& q = list_.wallPairs()[k];
        c += domain_->walls()[q.wall].distance(p_.x[q.i], n) < p_.radius[q.i];
    }
    return c;
}

std::size_t System::bridges() const
{
    std::size_t c = 0;
    for (const auto& r : pf_) c += (r.flags & 2) != 0;
    for (const auto& r : wf_) c += (r.flags & 2) != 0;
    return c;
}

double System::gravitationalEnergy() const
{
    double e = 0.0;
    for (std::size_t i = 0; i < p_.size(); ++i)
        if (p_.kind[i] == Free) e -= p_.mass[i]*dot(s_.gravity, p_.x[i]);
    return e;
}

double System::elasticEnergy() const
{
    double e = 0.0;
    for (const auto& q : list_.pairs())
    {
        const double delta = p_.radius[q.i] + p_.radius[q.j] - norm(p_.x[q.i] - imagePosition(q));
        if (delta > 0.0) e += law_.parts().normal.energy(delta);
    }
    Vec3 n;
    for (const auto& q : list_.wallPairs())
    {
        const double delta = p_.radius[q.i] - domain_->walls()[q.wall].distance(p_.x[q.i], n);
        if (delta > 0.0) e += wallLaw_.parts().normal.energy(delta);
    }
    return e;
}

} // namespace demcore
